"""A flexible body in an Exudyn system: Exudyn's floating-frame reduced-order body
(``ObjectFFRFreducedOrder``, added by ``ObjectFFRFreducedOrderInterface.AddObjectFFRFreducedOrder``)
on a 3D rigid-body node (Euler parameters) plus a ``NodeGenericODE2`` of modal coordinates.

The body frame is the FE model's frame (tube axis along local x from 0 to its length); the modal
coordinates are the Craig-Bampton basis without the six columns that fix the floating frame
(``ReducedModel.frame_columns``): the chord frame, at the first interface's point with its x axis
through the last interface's point (a single interface: clamped to it). Joints attach through ``MarkerSuperElementRigid`` /
``MarkerSuperElementPosition`` on an interface's node set, with weights that put the marker exactly
on the interface point (equal weights, corrected by the least change that moves their mean there).

:func:`flexible_body` builds a ``kind: flexible`` body of a 3D multibody pantograph as a
:class:`~pantocat.pantograph.bodies2d.BodyItems` (nodes in creation order, a marker at a
drawing-pose point): the body is placed like a rigid body (its drawing-pose centre of mass moved to
``position`` and the body turned by ``rotation``); its reduced model comes from the cache.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Callable

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np
from exudyn.FEM import ObjectFFRFreducedOrderInterface
from scipy.linalg import eigh

from ..config.flexible import FlexibleBody
from ..config.multibody import BodyModel, MultibodyPantograph
from ..errors import PantocatError
from .bodies2d import BodyItems
from .bodies3d import rotation_z
from .linkage import GRAVITY
from .reduced_body import RIGID, ReducedModel, reduced_model

EULER_PARAMETERS = 4   # rotation coordinates of the rigid-body node
RIGID_NODE_COORDINATES = 3 + EULER_PARAMETERS


def _skew(v: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def ffrf_interface(model: ReducedModel) -> ObjectFFRFreducedOrderInterface:
    """Exudyn's interface object filled from a (cached) reduced model, without the FE matrices."""
    if model.n_interfaces > 1:   # the chord frame fixes the rigid motion only with its interfaces apart along x
        first, last = (model.nodes[model.interface_nodes[i]][:, 0].mean() for i in (0, -1))
        if abs(last - first) < 1e-3 * np.ptp(model.nodes[:, 0]):
            raise PantocatError("a flexible body's chord frame needs its last interface apart from the first "
                                "along the body's axis (local x)")
    basis = model.basis[:, model.frame_columns]
    n_modes, n_nodes = basis.shape[1], len(model.nodes)
    data = {k: v for k, v in model.ffrf.items() if k != "trigList"}
    data.update(modeBasis=basis, trigList=model.ffrf["trigList"].tolist(), postProcessingModes={},
                infoList=[n_modes, n_nodes, 3, EULER_PARAMETERS, RIGID_NODE_COORDINATES,
                          RIGID_NODE_COORDINATES + n_modes],
                rigidBodyNodeType="NodeType.RotationEulerParameters", xRef=model.nodes.reshape(-1),
                totalMass=float(model.ffrf["Mtt"][0, 0]), chiUtilde=_skew(model.ffrf["chiU"]))
    cms = ObjectFFRFreducedOrderInterface()
    cms.SetWithDictionary(data)
    cms.nModes, cms.nNodes, cms.dim3D = int(n_modes), int(n_nodes), 3
    cms.nODE2rot, cms.nODE2rigid = EULER_PARAMETERS, RIGID_NODE_COORDINATES
    cms.nODE2FFRFreduced = RIGID_NODE_COORDINATES + int(n_modes)
    return cms


def exact_weights(points: np.ndarray, target: np.ndarray) -> np.ndarray:
    """Weights summing to one whose weighted mean of ``points`` (n, 3) is ``target``: equal weights
    plus the least-norm correction (an interface's node set is not symmetric to the last node)."""
    n = len(points)
    w0 = np.full(n, 1.0 / n)
    a = np.vstack([points.T, np.ones(n)])
    b = np.r_[target, 1.0]
    return w0 + a.T @ np.linalg.lstsq(a @ a.T, b - a @ w0, rcond=None)[0]


MARKER_NODES = 12   # nodes per joint marker (of an interface's node set)


def spread_nodes(points: np.ndarray, nodes: np.ndarray, count: int) -> np.ndarray:
    """``count`` nodes of the set spread over it (farthest-point sampling from the node farthest from
    the set's mean). Why: with RBE2 interfaces every basis vector moves an interface's node set
    rigidly, so a few non-collinear nodes give the same marker motion as all of them, while a joint
    marker costs per node and per mode in every residual (the constraint terms dominated the step)."""
    nodes = np.asarray(nodes)
    if len(nodes) <= count:
        return nodes
    p = points[nodes]
    chosen = [int(np.argmax(np.linalg.norm(p - p.mean(axis=0), axis=1)))]
    dist = np.linalg.norm(p - p[chosen[0]], axis=1)
    while len(chosen) < count:
        chosen.append(int(np.argmax(dist)))
        dist = np.minimum(dist, np.linalg.norm(p - p[chosen[-1]], axis=1))
    return nodes[np.sort(chosen)]


def point_marker(mbs: exu.MainSystem, obj: int, local: np.ndarray, nearest: int = 2 * MARKER_NODES) -> int:
    """A position marker at any point of a flexible body (FE frame, m), e.g. an FRF drive between its
    interfaces: on :data:`MARKER_NODES` of the ``nearest`` mesh nodes, spread over them, weighted so
    that their mean is the point (around a tube's axis: a patch of its inner wall). Not an interface's
    rigid ring: a load there deforms the wall locally, as a clamp of a test rig would."""
    nodes = np.asarray(mbs.GetObjectParameter(obj, "referencePositions"), float).reshape(-1, 3)
    local = np.asarray(local, float)
    near = np.argsort(np.linalg.norm(nodes - local, axis=1))[:nearest]
    chosen = spread_nodes(nodes, near, MARKER_NODES)
    weights = exact_weights(nodes[chosen], local)
    return mbs.AddMarker(eii.MarkerSuperElementPosition(bodyNumber=obj, meshNodeNumbers=[int(n) for n in chosen],
                                                        weightingFactors=[float(w) for w in weights]))


@dataclass
class FlexibleItems:
    """What :func:`add_flexible_body` created; ``marker(interface, rigid)`` gives a joint marker
    at interface ``interface``'s point (``points``: in the body frame, m)."""

    mbs: exu.MainSystem
    node: int                  # rigid-body node (reference frame)
    modal_node: int            # NodeGenericODE2 of the modal coordinates
    obj: int                   # ObjectFFRFreducedOrder
    nodes: list[int]
    model: ReducedModel
    stiffness: np.ndarray      # reduced stiffness of the modal coordinates (as Exudyn uses it)
    points: np.ndarray | None = None   # (n_interfaces, 3) interface points; None: their node sets' means
    _markers: dict = field(default_factory=dict)

    def interface_point(self, interface: int) -> np.ndarray:
        if self.points is not None:
            return np.asarray(self.points[interface], float)
        return self.model.nodes[self.model.interface_nodes[interface]].mean(axis=0)

    def marker(self, interface: int, rigid: bool = False) -> int:
        """A marker on interface ``interface``'s node set: position, or position and orientation."""
        key = (interface, rigid)
        if key not in self._markers:
            nodes = spread_nodes(self.model.nodes, self.model.interface_nodes[interface], MARKER_NODES)
            weights = exact_weights(self.model.nodes[nodes], self.interface_point(interface))
            cls = eii.MarkerSuperElementRigid if rigid else eii.MarkerSuperElementPosition
            self._markers[key] = self.mbs.AddMarker(cls(bodyNumber=self.obj, meshNodeNumbers=[int(n) for n in nodes],
                                                         weightingFactors=[float(w) for w in weights]))
        return self._markers[key]

    def modal_coordinates(self) -> np.ndarray:
        return np.asarray(self.mbs.GetNodeOutput(self.modal_node, exu.OutputVariableType.Coordinates), float)

    def centre_of_mass(self) -> np.ndarray:
        """m, global: the frame's position plus the rotated (deformed) local centre of mass
        chi_U + Phi_t^T M Psi q / m (Exudyn's mass integrals of the body)."""
        mbs, ffrf = self.mbs, self.model.ffrf
        pos = np.asarray(mbs.GetNodeOutput(self.node, exu.OutputVariableType.Position), float)
        rot = np.asarray(mbs.GetNodeOutput(self.node, exu.OutputVariableType.RotationMatrix), float).reshape(3, 3)
        local = ffrf["chiU"] + ffrf["mPhitTPsi"] @ self.modal_coordinates() / float(ffrf["Mtt"][0, 0])
        return pos + rot @ local


def modal_damping(stiffness: np.ndarray, mass: np.ndarray, damping_ratio: float) -> np.ndarray:
    """Damping matrix of the modal coordinates that gives each of their eigenmodes (the body with its
    first interface held: the floating frame's coordinates) the damping ratio ``damping_ratio``:
    D = M Phi diag(2 zeta omega_i) Phi^T M with Phi mass-normalised. Why modal, not proportional: the
    in-linkage modes of a body (pinned ends, 13-25 Hz here) lie far below its own first held or
    free-free mode, where stiffness-proportional damping would leave them almost undamped."""
    lam, phi = eigh(stiffness, mass)
    mp = mass @ phi
    return mp @ np.diag(2.0 * damping_ratio * np.sqrt(np.abs(lam))) @ mp.T


def add_flexible_body(mbs: exu.MainSystem, model: ReducedModel, *, position=(0.0, 0.0, 0.0),
                      rotation: np.ndarray | None = None, velocity=(0.0, 0.0, 0.0),
                      angular_velocity=(0.0, 0.0, 0.0), modal_coordinates: np.ndarray | None = None,
                      gravity=(0.0, 0.0, 0.0), name: str = "", points: np.ndarray | None = None,
                      color=(0.1, 0.6, 0.9, 1.0), damping_ratio: float = 0.0) -> FlexibleItems:
    """Add the body with its frame at ``position`` (m) and ``rotation`` (3x3, body to global);
    ``angular_velocity`` in global coordinates (rad/s); ``modal_coordinates``: initial deformation;
    ``gravity`` (m/s^2) as Exudyn's mass-proportional load; ``points``: interface points, body frame;
    ``damping_ratio``: structural damping of each elastic mode (:func:`modal_damping`)."""
    cms = ffrf_interface(model)
    rot = np.eye(3) if rotation is None else np.asarray(rotation, float)
    made = cms.AddObjectFFRFreducedOrder(mbs, positionRef=list(position), initialVelocity=list(velocity),
                                         rotationMatrixRef=rot, initialAngularVelocity=list(angular_velocity),
                                         gravity=list(gravity), name=name, color=list(color))
    if modal_coordinates is not None:
        mbs.SetNodeParameter(made["nGenericODE2"], "initialCoordinates", [float(v) for v in modal_coordinates])
    if damping_ratio > 0.0:
        damping = modal_damping(np.asarray(cms.stiffnessMatrixReduced), np.asarray(cms.massMatrixReduced),
                                damping_ratio)
        mbs.SetObjectParameter(made["oFFRFreducedOrder"], "dampingMatrixReduced", damping)
    mbs.SetObjectParameter(made["oFFRFreducedOrder"], "VshowNodes", False)
    return FlexibleItems(mbs, made["nRigidBody"], made["nGenericODE2"], made["oFFRFreducedOrder"],
                         [made["nRigidBody"], made["nGenericODE2"]], model, np.asarray(cms.stiffnessMatrixReduced),
                         None if points is None else np.asarray(points, float))


def strain_energy(mbs: exu.MainSystem, items: FlexibleItems) -> float:
    """J: 1/2 q^T K q of the modal coordinates (the body's only elastic term)."""
    q = items.modal_coordinates()
    return 0.5 * float(q @ items.stiffness @ q)


# -- a body of the 3D multibody pantograph ----------------------------------------------------
def _in_plane(p: np.ndarray | tuple) -> np.ndarray:
    """A drawing-pose point as 3D (x, y, z = 0 when only x, y are given)."""
    p = np.asarray(p, float)
    return np.r_[p, 0.0] if len(p) == 2 else p


def frame_angle(flex: FlexibleBody) -> float:
    """rad: the FE frame's x axis (the tube axis, a frame's first member) in the drawing pose."""
    return float(np.arctan2(flex.direction[1], flex.direction[0]))


def drawing_to_local(flex: FlexibleBody, p_draw) -> np.ndarray:
    """A drawing-pose point in the FE frame (m)."""
    start, rot_d = drawing_frame(flex)
    return rot_d.T @ (_in_plane(p_draw) - start)


def drawing_frame(flex: FlexibleBody) -> tuple[np.ndarray, np.ndarray]:
    """Origin (m) and rotation of the FE frame in the drawing pose: the tube's axis (local x) starts
    at ``flex.start`` along ``flex.direction``; local y is in the pantograph's plane, z normal to it."""
    return _in_plane(flex.start), rotation_z(frame_angle(flex))


@dataclass
class FlexibleBodyItems(BodyItems):
    """``BodyItems`` of a flexible body (``node``: its floating frame) plus the body itself."""

    items: FlexibleItems | None = None
    model: ReducedModel | None = None


def _interface_marker(items: FlexibleItems, flex: FlexibleBody, name: str, start: np.ndarray,
                      rot_d: np.ndarray) -> Callable[[np.ndarray, bool], int]:
    """marker(point in the drawing pose, rigid): on the interface at that point, else refused."""
    def marker(p_draw: np.ndarray, rigid: bool = False) -> int:
        local = rot_d.T @ (_in_plane(p_draw) - start)
        dist = np.linalg.norm(items.points - local, axis=1)
        i = int(np.argmin(dist))
        if dist[i] > flex.interface_tolerance:
            raise PantocatError(f"flexible body '{name}': nothing attaches at {np.round(_in_plane(p_draw), 4).tolist()} m "
                                f"(drawing pose), {1e3 * dist[i]:.1f} mm from its nearest interface "
                                f"'{flex.interfaces[i]}'; its interfaces are {', '.join(flex.interfaces)}")
        return items.marker(i, rigid)
    return marker


def flexible_body(mbs: exu.MainSystem, body: BodyModel, position: np.ndarray, rotation: np.ndarray,
                  initial: Callable[[int], np.ndarray] | None = None, *, gravity: float = GRAVITY,
                  color=(0.1, 0.6, 0.9, 1.0)) -> FlexibleBodyItems:
    """A ``kind: flexible`` body with its weight: the drawing pose moved so that the body's centre of
    mass ``body.centre_of_mass`` is at ``position`` (m, 3D) and turned by ``rotation`` (3x3, from the
    drawing pose). ``initial(n)`` gives the displacement coordinates of each node it creates, in
    order (rigid-body node: 3 + 4 Euler parameters; modal node: the modes), e.g. a static state."""
    flex = body.flexible
    model = reduced_model(flex)
    start, rot_d = drawing_frame(flex)
    rot = np.asarray(rotation, float)
    origin = np.asarray(position, float) + rot @ (start - _in_plane(body.centre_of_mass))
    points = np.array(flex.interface_points, float)
    items = add_flexible_body(mbs, model, position=origin, rotation=rot @ rot_d, gravity=(0.0, -gravity, 0.0),
                              name=body.name, points=points, color=color, damping_ratio=flex.damping_ratio)
    if initial is not None:
        for node, n in ((items.node, RIGID_NODE_COORDINATES), (items.modal_node, model.basis.shape[1] - RIGID)):
            mbs.SetNodeParameter(node, "initialCoordinates", [float(v) for v in initial(n)])
    return FlexibleBodyItems(items.node, items.obj, list(items.nodes),
                             _interface_marker(items, flex, body.name, start, rot_d), frame_angle(flex),
                             items=items, model=model)


def rigid_twin(model: MultibodyPantograph) -> MultibodyPantograph:
    """The same pantograph with every flexible body rigid (its tube's mass, centre of mass and
    inertia): the static start of a flexible pantograph. Why: Exudyn's static solver stagnated on the
    linkage with a flexible tie rod (relative residual 2.6e-3 after 25 Newton steps, contraction 0.99
    per step, also with numerical Jacobians), while the rigid linkage converges in a few steps; the
    flexible bodies then start undeformed at the twin's equilibrium (their static sag under their own
    weight and the rod forces is a transient of the first steps)."""
    bodies = tuple(replace(b, kind="rigid", flexible=None) if b.flexible is not None else b for b in model.bodies)
    return replace(model, bodies=bodies)


def linkage_body(mbs: exu.MainSystem, body: BodyModel, ref: np.ndarray, init: Callable[[int], np.ndarray],
                 graphics: list, kind=None) -> FlexibleBodyItems:
    """The multibody builder's body-kind entry (``_BODY_BUILDERS['flexible']``): ``ref`` is the
    planar pose (x, y, rotation) of the body's centre of mass, ``kind`` the layout's bodies module
    (only the 3D one can carry a reduced-order body); ``init(6)`` the rigid twin's displacement of
    that pose (x, y, z, three angles: :func:`rigid_twin`), the body is built undeformed there.
    ``graphics`` is not used: Exudyn draws the deformed FE surface."""
    if kind is not None and getattr(kind, "COORDINATES", 0) != 6:
        raise PantocatError(f"flexible body '{body.name}' needs the 3D pantograph (dimensions: 3)")
    d = np.asarray(init(6), float)
    if np.any(np.abs(d[2:5]) > 1e-9):
        raise PantocatError(f"flexible body '{body.name}': its start pose leaves the pantograph's plane")
    position = np.array([ref[0] + d[0], ref[1] + d[1], 0.0])
    return flexible_body(mbs, body, position, rotation_z(float(ref[2] + d[5])))
