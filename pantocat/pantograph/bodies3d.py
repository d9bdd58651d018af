"""3D multibody items of the pantograph linkage: the only module that creates 3D rigid nodes,
bodies and joints (``NodeRigidBodyRxyz``, ``ObjectRigidBody``, ``ObjectJointGeneric``, ...), with
the same functions as :mod:`~pantocat.pantograph.bodies2d` so the linkage builder is one code path.

The linkage is a planar mechanism (x along the track, y up, z lateral) built from 3D bodies. Each
body's node has six coordinates: x, y, z and Tait-Bryan angles about x, y, z (:data:`ROTATION` is
the last: with the other two held at zero it is the planar rotation, so the piston, the sensors
and the static state read the same numbers as in 2D; the xyz angles are singular only at 90 deg
about y, which a body rotating about z never reaches).

Closed loops of full revolute joints are redundant in 3D (each extra loop repeats three
out-of-plane constraints, and Exudyn's solver does not accept a singular constraint Jacobian).
So, as usual for a planar mechanism modelled in 3D, the joints of a *spanning tree* from the base
hold each body in the plane once, and the loop-closing joints act in the plane only:

- tree revolute: ``ObjectJointGeneric`` with all axes but the rotation about z constrained (a full
  revolute joint);
- loop-closing revolute: ``ObjectJointGeneric`` constraining the x and y translation only
  (the planar pin: in 3D a pin with a cylindrical / spherical clearance out of the plane);
- bushing: the radial rubber eye as a Cartesian spring-damper in x and y, as in 2D; a bushing that
  is the tree edge of a body (the upper rod, held only by its two rod eyes) also holds that body's
  out-of-plane motion (z, tilt about x and y: a stiff eye, ``ObjectJointGeneric``).

A strip slides on the bow along the bow's local y axis (``ObjectJointGeneric`` free in local y
only) and has the strip's working length across the track, for drawing and as contact geometry
(:class:`~pantocat.pantograph.head3d.HeadProfile`). The strip does not roll: a wire off the strip
centre gives no moment about the track axis (the lateral position moves the contact point, not the
strip). Inertia out of the plane: the in-plane value for all three axes (assumed; those rotations
are held by the joints, so it carries no dynamics here). A flexible (Craig-Bampton) body is one
more builder returning :class:`BodyItems` (nodes + rigid markers) beside :func:`rigid_body`.
"""
from __future__ import annotations

from typing import Callable

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from .bodies2d import BodyItems, add_weight, hold_to_ground

X, Y, Z, ROTATION = 0, 1, 2, 5
COORDINATES = 6  # per 3D rigid-body node (x, y, z, three Tait-Bryan angles)
RIGID_JOINT_MARKERS = True   # joints need rigid markers (frames), not only positions
_HIDDEN = {'show': False, 'drawSize': -1.0, 'color': [-1.0] * 4}
_AT_REST = [0.0] * COORDINATES
_REVOLUTE_Z = [1, 1, 1, 1, 1, 0]      # a full revolute joint about z
_IN_PLANE = [1, 1, 0, 0, 0, 0]        # a pin closing a loop: x, y only
_OUT_OF_PLANE = [0, 0, 1, 1, 1, 0]    # z and the tilts (the radial part is the bushing's spring)
_SLIDE_Y = [1, 0, 1, 1, 1, 1]         # a prismatic joint along the bow's local y


def planar_state(q: np.ndarray) -> list[float]:
    """(x, y, rotation) of the linkage as node coordinates (x, y, z = 0, 0, 0, rotation)."""
    return [float(q[0]), float(q[1]), 0.0, 0.0, 0.0, float(q[2])]


def rigid_markers(mbs: exu.MainSystem, obj: int, c0: np.ndarray) -> Callable[[np.ndarray, bool], int]:
    """Markers on a rigid body whose centre of mass is at ``c0`` (x, y) in the drawing pose; a
    point may give z (lateral)."""
    def marker(p_draw: np.ndarray, rigid: bool = False) -> int:
        p = np.asarray(p_draw, float)
        local = [float(p[0] - c0[0]), float(p[1] - c0[1]), float(p[2]) if len(p) > 2 else 0.0]
        cls = eii.MarkerBodyRigid if rigid else eii.MarkerBodyPosition
        return mbs.AddMarker(cls(bodyNumber=obj, localPosition=local))
    return marker


def _node(mbs: exu.MainSystem, reference, initial) -> int:
    ref = reference if len(reference) == COORDINATES else planar_state(reference)
    return mbs.AddNode(eii.NodeRigidBodyRxyz(referenceCoordinates=[float(v) for v in ref],
                                             initialCoordinates=[float(v) for v in initial],
                                             initialVelocities=list(_AT_REST)))


def _body(mbs: exu.MainSystem, node: int, mass: float, inertia: float, graphics: list) -> int:
    return mbs.AddObject(eii.ObjectRigidBody(nodeNumber=node, mass=mass, inertia=[inertia] * 3 + [0.0] * 3,
                                             visualization=eii.VObjectRigidBody(graphicsData=graphics)))


def rigid_body(mbs: exu.MainSystem, mass: float, inertia: float, reference: np.ndarray, initial: np.ndarray,
               centre_of_mass: np.ndarray, graphics: list) -> BodyItems:
    """A rigid body with its weight; ``reference`` (x, y, rotation) of the planar pose (or the six
    node coordinates), absolute; ``initial`` six displacements; ``inertia`` kg m^2 about z."""
    node = _node(mbs, reference, initial)
    obj = _body(mbs, node, mass, inertia, graphics)
    add_weight(mbs, obj)
    return BodyItems(node, obj, [node], rigid_markers(mbs, obj, np.asarray(centre_of_mass, float)))


def held_frame(mbs: exu.MainSystem, reference: np.ndarray, initial: np.ndarray, ground_marker: int,
               vertical_offset: Callable | int = 0) -> BodyItems:
    """The base frame: a body held on all six coordinates to the ground; ``vertical_offset`` (an
    Exudyn offset user function) moves it vertically (car-body motion)."""
    node = _node(mbs, reference, initial)
    obj = _body(mbs, node, 1.0, 1.0, [])
    hold_to_ground(mbs, node, COORDINATES, ground_marker, vertical_offset)  # y is coordinate 1 in both
    return BodyItems(node, obj, [node], rigid_markers(mbs, obj, np.zeros(2)))


def _joint(mbs: exu.MainSystem, markers: list[int], axes: list[int], turn0: float = 0.0) -> int:
    """``turn0`` (rad about z): the joint frame is marker 0's frame turned by it. Exudyn 1.13 marks
    ``rotationMarker0`` deprecated in favour of a marker's ``localHT``, which a flexible body's
    ``MarkerSuperElementRigid`` does not have (a welded hub as in multibody._pivot_hub would be the way then)."""
    extra = {} if turn0 == 0.0 else {"rotationMarker0": rotation_z(turn0).tolist()}
    return mbs.AddObject(eii.ObjectJointGeneric(markerNumbers=markers, constrainedAxes=axes, **extra,
                                                visualization=eii.VObjectJointGeneric(show=False)))


def rotation_z(angle: float) -> np.ndarray:
    """3x3 rotation about z (normal to the pantograph's plane), rad."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def revolute(mbs: exu.MainSystem, markers: list[int], tree: bool = True) -> int:
    """A pin about z between two rigid markers: a full revolute joint on a spanning-tree edge,
    the in-plane pin where it closes a loop."""
    return _joint(mbs, markers, _REVOLUTE_Z if tree else _IN_PLANE)


def bushing(mbs: exu.MainSystem, markers: list[int], stiffness: float, damping: float, tree: bool = True) -> int:
    """A stiff radial spring-damper in the plane where real pantographs have rubber eyes; on a
    spanning-tree edge the eye also holds the body out of the plane."""
    if tree:
        _joint(mbs, markers, _OUT_OF_PLANE)
    return mbs.AddObject(eii.ObjectConnectorCartesianSpringDamper(
        markerNumbers=markers, stiffness=[stiffness, stiffness, 0.0], damping=[damping, damping, 0.0],
        visualization=_HIDDEN))


def coordinate_marker(mbs: exu.MainSystem, node: int, coordinate: int) -> int:
    return mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=node, coordinate=coordinate))


def strip_graphics(length: float | None) -> list:
    """A strip across the track (its working length; 1 m when the file gives none)."""
    return [exu.graphics.Brick(centerPoint=[0.0, -0.01, 0.0], size=[0.06, 0.02, float(length or 1.0)],
                               color=exu.graphics.color.grey)]


def sliding_strip(mbs: exu.MainSystem, position: np.ndarray, rotation: float, initial: np.ndarray, mass: float,
                  inertia: float, bow_marker: Callable[[], int], length: float | None = None,
                  graphics: list | None = None, seat_angle: float = 0.0) -> tuple[int, int]:
    """A contact strip (or its carrier): a rigid body sliding along the bow's local y axis (on the
    rigid marker ``bow_marker()`` of the bow), ``length`` m across the track; returns (node, body).
    ``graphics`` replaces the strip's drawing. ``seat_angle`` (rad): how far the marker's frame is
    turned from the bow's frame (a flexible bow's marker carries its FE frame, the chord): the joint
    frame is turned back by it, so the strip slides along the bow's y whatever the chord."""
    node = _node(mbs, [position[0], position[1], rotation], initial)
    obj = _body(mbs, node, mass, inertia, strip_graphics(length) if graphics is None else graphics)
    add_weight(mbs, obj)
    on_strip = mbs.AddMarker(eii.MarkerBodyRigid(bodyNumber=obj, localPosition=[0.0, 0.0, 0.0]))
    _joint(mbs, [bow_marker(), on_strip], _SLIDE_Y, -seat_angle)
    return node, obj


def centre_marker(mbs: exu.MainSystem, obj: int) -> int:
    """A position marker at a body's reference point."""
    return mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=obj, localPosition=[0.0, 0.0, 0.0]))
