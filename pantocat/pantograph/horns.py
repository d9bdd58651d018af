"""Where a multibody pantograph's horns are while it moves: each horn polyline (``head.horns``, the
horn's top surface in the drawing pose) fixed in the frame of an anchor marker on the bow.

A rigid bow: the anchor is a ``MarkerBodyRigid`` at the horn's inner end (at the strip end). A
flexible bow: a ``MarkerSuperElementRigid`` on the bow's interface nearest the horn's inner end in
the pantograph's plane (its node set's mean position and rotation): the horn moves with those mesh
nodes, deformation included. The shipped flexible bow is a planar frame that lumps the head's
lateral extent into its plane (``docs/flexible-bodies.md``), so its horns follow the frame's
deformation at that interface (bending and twist of the cross beam in the plane), not a lateral
bending of their own.

The points are read once after ``Assemble`` (the static start) in the anchor's frame; later,
p = P(t) + R(t) p_local. The horn's contact force goes to the anchor as a force and the torque of
its lever (``contact/switch.py``).
"""
from __future__ import annotations

from dataclasses import dataclass

import exudyn as exu
import numpy as np

from ..config.multibody import MultibodyPantograph
from . import flexible_body

_OUT = exu.OutputVariableType


@dataclass
class HornAnchor:
    """A marker on the bow and the horn polylines in its frame (m)."""

    marker: int
    drawing: dict[str, np.ndarray]        # horn name -> (k, 3) polyline in the drawing pose
    local: dict[str, np.ndarray] | None = None

    def pose(self, mbs: exu.MainSystem) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Anchor position, velocity (m, m/s), rotation matrix and angular velocity (rad/s), global."""
        m = self.marker
        return (np.asarray(mbs.GetMarkerOutput(m, _OUT.Position), float),
                np.asarray(mbs.GetMarkerOutput(m, _OUT.Velocity), float),
                np.asarray(mbs.GetMarkerOutput(m, _OUT.RotationMatrix), float).reshape(3, 3),
                np.asarray(mbs.GetMarkerOutput(m, _OUT.AngularVelocity), float))


def _global_static(mbs: exu.MainSystem, model: MultibodyPantograph, built, p: np.ndarray) -> np.ndarray:
    """A drawing-pose point of the bow where the built (static) bow has it: the body's frame node's
    position and rotation (a flexible bow starts undeformed: its floating frame's point)."""
    body = model.body(model.head_body)
    if body.flexible is not None:
        local = flexible_body.drawing_to_local(body.flexible, p)
    else:
        local = np.array([p[0] - body.centre_of_mass[0], p[1] - body.centre_of_mass[1], p[2]])
    node, initial = built.body_nodes[model.head_body], exu.ConfigurationType.Initial
    pos = np.asarray(mbs.GetNodeOutput(node, _OUT.Position, initial), float)
    rot = np.asarray(mbs.GetNodeOutput(node, _OUT.RotationMatrix, initial), float).reshape(3, 3)
    return pos + rot @ local


def horn_anchor(mbs: exu.MainSystem, model: MultibodyPantograph, built) -> HornAnchor | None:
    """The anchor marker on the bow (before ``Assemble``); None if the model has no horns."""
    if not model.horns:
        return None
    body = model.body(model.head_body)
    items = built.items[model.head_body]
    roots = [min(h, key=lambda q: abs(q[2])) for h in model.horns]
    root = np.array([np.mean([r[0] for r in roots]), np.mean([r[1] for r in roots])])
    if body.flexible is not None:   # the interface nearest the horns' inner ends, in the plane
        pts = model.point_map
        name = min(body.flexible.interfaces, key=lambda n: float(np.linalg.norm(pts[n] - root)))
        root = pts[name]
    marker = items.marker(np.array([root[0], root[1], 0.0]), True)
    drawing = {("horn_right" if h[-1][2] > 0 else "horn_left"): np.array(h, float) for h in model.horns}
    return HornAnchor(marker, drawing)


def bind(mbs: exu.MainSystem, anchor: HornAnchor, model: MultibodyPantograph, built) -> None:
    """After ``Assemble``: the horn polylines in the anchor's frame at the static start."""
    p0 = np.asarray(mbs.GetMarkerOutput(anchor.marker, _OUT.Position, exu.ConfigurationType.Initial), float)
    r0 = np.asarray(mbs.GetMarkerOutput(anchor.marker, _OUT.RotationMatrix, exu.ConfigurationType.Initial),
                    float).reshape(3, 3)
    anchor.local = {n: np.array([r0.T @ (_global_static(mbs, model, built, p) - p0) for p in line])
                    for n, line in anchor.drawing.items()}
