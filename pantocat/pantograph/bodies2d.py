"""Planar multibody items of the pantograph linkage: the only module that creates planar nodes,
bodies and joints (``NodeRigidBody2D``, ``ObjectRigidBody2D``, ``ObjectJointRevolute2D``, ...).

A body is described to the linkage builder by :class:`BodyItems`: its nodes and a function that
gives a marker at a point of the drawing pose. The linkage builder only uses that, so a 3D rigid
body or a flexible (Craig-Bampton) body is a builder in a module beside this one.

Node coordinates of a planar rigid body: x, y, rotation (:data:`X`, :data:`Y`, :data:`ROTATION`).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from .linkage import GRAVITY

X, Y, ROTATION = 0, 1, 2
COORDINATES = 3  # per planar rigid-body node
RIGID_JOINT_MARKERS = False   # pins and bushings join position markers
_HIDDEN = {'show': False, 'drawSize': -1.0, 'color': [-1.0] * 4}
_AT_REST = [0.0, 0.0, 0.0]


@dataclass
class BodyItems:
    """What a body builder created. Joints, springs and loads only use ``marker``."""

    node: int                 # the body's reference node
    obj: int
    nodes: list[int]          # every node it created, in order (initial coordinates follow it)
    marker: Callable[[np.ndarray, bool], int]   # (point in the drawing pose, with orientation?) -> marker
    marker_turn: float = 0.0  # rad about z, rigid markers' frames from the body's frame (a flexible body's: its chord)


def rigid_markers(mbs: exu.MainSystem, obj: int, c0: np.ndarray) -> Callable[[np.ndarray, bool], int]:
    """Markers on a rigid body whose centre of mass is at ``c0`` in the drawing pose."""
    def marker(p_draw: np.ndarray, rigid: bool = False) -> int:
        local = [float(v) for v in (np.asarray(p_draw, float) - c0)] + [0.0]
        cls = eii.MarkerBodyRigid if rigid else eii.MarkerBodyPosition
        return mbs.AddMarker(cls(bodyNumber=obj, localPosition=local))
    return marker


def add_weight(mbs: exu.MainSystem, obj: int) -> None:
    """The body's weight (along -y), for any body kind."""
    mbs.AddLoad(eii.LoadMassProportional(markerNumber=mbs.AddMarker(eii.MarkerBodyMass(bodyNumber=obj)),
                                         loadVector=[0.0, -GRAVITY, 0.0]))


def rigid_body(mbs: exu.MainSystem, mass: float, inertia: float, reference: np.ndarray, initial: np.ndarray,
               centre_of_mass: np.ndarray, graphics: list) -> BodyItems:
    """A rigid body with its weight; ``reference`` (x, y, rotation) absolute, ``initial`` displacements."""
    node = mbs.AddNode(eii.NodeRigidBody2D(referenceCoordinates=[float(v) for v in reference],
                                           initialCoordinates=[float(v) for v in initial],
                                           initialVelocities=list(_AT_REST)))
    obj = mbs.AddObject(eii.ObjectRigidBody2D(nodeNumber=node, mass=mass, inertia=inertia,
                                              visualization=eii.VObjectRigidBody2D(graphicsData=graphics)))
    add_weight(mbs, obj)
    return BodyItems(node, obj, [node], rigid_markers(mbs, obj, np.asarray(centre_of_mass, float)))


def held_frame(mbs: exu.MainSystem, reference: np.ndarray, initial: np.ndarray, ground_marker: int,
               vertical_offset: Callable | int = 0) -> BodyItems:
    """The base frame: a body held on x, y and rotation to the ground; ``vertical_offset`` (an Exudyn
    offset user function) moves it vertically (car-body motion)."""
    node = mbs.AddNode(eii.NodeRigidBody2D(referenceCoordinates=list(reference), initialCoordinates=list(initial),
                                           initialVelocities=list(_AT_REST)))
    obj = mbs.AddObject(eii.ObjectRigidBody2D(nodeNumber=node, mass=1.0, inertia=1.0))
    hold_to_ground(mbs, node, COORDINATES, ground_marker, vertical_offset)
    return BodyItems(node, obj, [node], rigid_markers(mbs, obj, np.zeros(2)))


def hold_to_ground(mbs: exu.MainSystem, node: int, coordinates: int, ground_marker: int,
                   vertical_offset: Callable | int = 0) -> None:
    """Hold a node's first ``coordinates`` to the ground; the vertical one (y) follows ``vertical_offset``."""
    for coord in range(coordinates):
        mk = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=node, coordinate=coord))
        mbs.AddObject(eii.ObjectConnectorCoordinate(markerNumbers=[ground_marker, mk],
                                                    offsetUserFunction=vertical_offset if coord == Y else 0,
                                                    visualization=_HIDDEN))


def revolute(mbs: exu.MainSystem, markers: list[int], tree: bool = True) -> int:
    """A pin (``tree``: whether it is a spanning-tree edge, which only a 3D linkage needs)."""
    return mbs.AddObject(eii.ObjectJointRevolute2D(markerNumbers=markers, visualization=_HIDDEN))


def bushing(mbs: exu.MainSystem, markers: list[int], stiffness: float, damping: float, tree: bool = True) -> int:
    """A stiff radial spring-damper where real pantographs have rubber eyes."""
    return mbs.AddObject(eii.ObjectConnectorCartesianSpringDamper(
        markerNumbers=markers, stiffness=[stiffness, stiffness, 0.0], damping=[damping, damping, 0.0],
        visualization=_HIDDEN))


def coordinate_marker(mbs: exu.MainSystem, node: int, coordinate: int) -> int:
    return mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=node, coordinate=coordinate))


def sliding_strip(mbs: exu.MainSystem, position: np.ndarray, rotation: float, initial: np.ndarray, mass: float,
                  inertia: float, bow_marker: Callable[[], int], length: float | None = None,
                  graphics: list | None = None, seat_angle: float = 0.0) -> tuple[int, int]:
    """A contact strip (or its carrier): a rigid body sliding along the bow's vertical axis
    (prismatic joint on the rigid marker ``bow_marker()`` of the bow); returns (node, body).
    ``length`` (across the track) is drawn by the 3D strip only; ``graphics`` replaces the strip's
    drawing; ``seat_angle`` (the marker frame's turn, a flexible bow's) must be 0: a planar bow is rigid."""
    if seat_angle != 0.0:
        raise ValueError("a planar bow is rigid: its markers are not turned")
    node = mbs.AddNode(eii.NodeRigidBody2D(referenceCoordinates=[float(position[0]), float(position[1]), rotation],
                                           initialCoordinates=list(initial), initialVelocities=list(_AT_REST)))
    drawing = graphics if graphics is not None else [
        exu.graphics.Brick(centerPoint=[0.0, -0.01, 0.0], size=[0.06, 0.02, 0.05], color=exu.graphics.color.grey)]
    obj = mbs.AddObject(eii.ObjectRigidBody2D(nodeNumber=node, mass=mass, inertia=inertia,
                                              visualization=eii.VObjectRigidBody2D(graphicsData=drawing)))
    add_weight(mbs, obj)
    on_bow = bow_marker()
    on_strip = mbs.AddMarker(eii.MarkerBodyRigid(bodyNumber=obj, localPosition=[0.0, 0.0, 0.0]))
    mbs.AddObject(eii.ObjectJointPrismatic2D(markerNumbers=[on_bow, on_strip], axisMarker0=[0.0, 1.0, 0.0],
                                             normalMarker1=[1.0, 0.0, 0.0], visualization=_HIDDEN))
    return node, obj


def centre_marker(mbs: exu.MainSystem, obj: int) -> int:
    """A position marker at a body's reference point."""
    return mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=obj, localPosition=[0.0, 0.0, 0.0]))
