"""A flexible body in an Exudyn system: Exudyn's floating-frame reduced-order body
(``ObjectFFRFreducedOrder``, added by ``ObjectFFRFreducedOrderInterface.AddObjectFFRFreducedOrder``)
on a 3D rigid-body node (Euler parameters) plus a ``NodeGenericODE2`` of modal coordinates.

The body frame is the FE model's frame (tube axis along local x from 0 to its length); the modal
coordinates are the Craig-Bampton basis without the first interface's rigid-body columns, so the
floating frame follows the first interface. Joints attach through ``MarkerSuperElementRigid`` /
``MarkerSuperElementPosition`` on an interface's node set (equal weights).

Only a standalone use is built so far (a body in an otherwise empty system): the 3D pantograph
that would place these bodies in the linkage is not in this version.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np
from exudyn.FEM import ObjectFFRFreducedOrderInterface

from .reduced_body import RIGID, ReducedModel

EULER_PARAMETERS = 4   # rotation coordinates of the rigid-body node


def _skew(v: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def ffrf_interface(model: ReducedModel) -> ObjectFFRFreducedOrderInterface:
    """Exudyn's interface object filled from a (cached) reduced model, without the FE matrices."""
    basis = model.basis[:, RIGID:]
    n_modes, n_nodes = basis.shape[1], len(model.nodes)
    data = {k: v for k, v in model.ffrf.items() if k != "trigList"}
    data.update(modeBasis=basis, trigList=model.ffrf["trigList"].tolist(), postProcessingModes={},
                infoList=[n_modes, n_nodes, 3, EULER_PARAMETERS, 3 + EULER_PARAMETERS, 3 + EULER_PARAMETERS + n_modes],
                rigidBodyNodeType="NodeType.RotationEulerParameters", xRef=model.nodes.reshape(-1),
                totalMass=float(model.ffrf["Mtt"][0, 0]), chiUtilde=_skew(model.ffrf["chiU"]))
    cms = ObjectFFRFreducedOrderInterface()
    cms.SetWithDictionary(data)
    cms.nModes, cms.nNodes, cms.dim3D = int(n_modes), int(n_nodes), 3
    cms.nODE2rot, cms.nODE2rigid, cms.nODE2FFRFreduced = EULER_PARAMETERS, 3 + EULER_PARAMETERS, 3 + EULER_PARAMETERS + int(n_modes)
    return cms


@dataclass
class FlexibleItems:
    """What :func:`add_flexible_body` created; ``marker(interface, rigid)`` gives a joint marker."""

    mbs: exu.MainSystem
    node: int                  # rigid-body node (reference frame)
    modal_node: int            # NodeGenericODE2 of the modal coordinates
    obj: int                   # ObjectFFRFreducedOrder
    nodes: list[int]
    model: ReducedModel
    stiffness: np.ndarray      # reduced stiffness of the modal coordinates (as Exudyn uses it)
    _markers: dict = field(default_factory=dict)

    def marker(self, interface: int, rigid: bool = False) -> int:
        """A marker on interface ``interface``'s node set: position, or position and orientation."""
        key = (interface, rigid)
        if key not in self._markers:
            nodes = [int(n) for n in self.model.interface_nodes[interface]]
            weights = [1.0 / len(nodes)] * len(nodes)
            cls = eii.MarkerSuperElementRigid if rigid else eii.MarkerSuperElementPosition
            self._markers[key] = self.mbs.AddMarker(cls(bodyNumber=self.obj, meshNodeNumbers=nodes,
                                                         weightingFactors=weights))
        return self._markers[key]


def add_flexible_body(mbs: exu.MainSystem, model: ReducedModel, *, position=(0.0, 0.0, 0.0),
                      rotation: np.ndarray | None = None, velocity=(0.0, 0.0, 0.0),
                      angular_velocity=(0.0, 0.0, 0.0), modal_coordinates: np.ndarray | None = None,
                      gravity=(0.0, 0.0, 0.0), name: str = "") -> FlexibleItems:
    """Add the body with its frame at ``position`` (m) and ``rotation`` (3x3, body to global);
    ``angular_velocity`` in global coordinates (rad/s); ``modal_coordinates``: initial deformation."""
    cms = ffrf_interface(model)
    rot = np.eye(3) if rotation is None else np.asarray(rotation, float)
    made = cms.AddObjectFFRFreducedOrder(mbs, positionRef=list(position), initialVelocity=list(velocity),
                                         rotationMatrixRef=rot, initialAngularVelocity=list(angular_velocity),
                                         gravity=list(gravity), name=name)
    if modal_coordinates is not None:
        mbs.SetNodeParameter(made["nGenericODE2"], "initialCoordinates", [float(v) for v in modal_coordinates])
    return FlexibleItems(mbs, made["nRigidBody"], made["nGenericODE2"], made["oFFRFreducedOrder"],
                         [made["nRigidBody"], made["nGenericODE2"]], model, np.asarray(cms.stiffnessMatrixReduced))


def strain_energy(mbs: exu.MainSystem, items: FlexibleItems) -> float:
    """J: 1/2 q^T K q of the modal coordinates (the body's only elastic term)."""
    q = np.asarray(mbs.GetNodeOutput(items.modal_node, exu.OutputVariableType.Coordinates), float)
    return 0.5 * float(q @ items.stiffness @ q)
