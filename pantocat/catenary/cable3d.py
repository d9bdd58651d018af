"""The 3D ANCF cable element (``ObjectANCFCable`` on ``NodePointSlope1`` nodes): its node layout,
and the cable element of each dimension (:func:`cable_element`).

A node carries six coordinates, position then slope: ``[x, y, z, x', y', z']`` (' = d/ds along the
reference arc). The cable has no torsion. Position along an element is the cubic Hermite
interpolation of the two nodes (the same shape functions as the planar cable,
:func:`pantocat.catenary.cable2d.hermite`), shape ``k`` acting on node ``k // 2``, on the
position (k even) or the slope (k odd) coordinate of each direction (``shape_coordinates``).
"""
from __future__ import annotations

from dataclasses import dataclass

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from .cable2d import PLANAR, PlanarCable

_HIDDEN_NODE = {'show': False, 'drawSize': -1.0, 'color': [-1.0] * 4}


@dataclass(frozen=True)
class SpatialCable(PlanarCable):
    """Coordinate layout and Exudyn items of the 3D ANCF cable: the same attributes as the planar
    element (:data:`pantocat.catenary.cable2d.PLANAR`), so code that asks the element where a
    height or a slope lives works on both."""

    name: str = "3D ANCF cable"
    coordinates: tuple[str, ...] = ("x", "y", "z", "dx/ds", "dy/ds", "dz/ds")
    X: int = 0
    Y: int = 1
    Z: int = 2
    X_S: int = 3
    Y_S: int = 4
    Z_S: int = 5
    dimensions: int = 3

    @property
    def positions(self) -> tuple[int, ...]:
        return self.X, self.Y, self.Z

    @property
    def lateral(self) -> tuple[int, int]:
        """The lateral field's coordinates of a node: value and slope."""
        return self.Z, self.Z_S

    def reference_nodes(self, node_x: np.ndarray, y: np.ndarray, z: np.ndarray | None = None):
        """(positions, unit tangents), each (node, 3), of a wire laid through (x, y, z)."""
        z = np.zeros_like(node_x) if z is None else np.asarray(z, dtype=float)
        t = np.column_stack([np.gradient(node_x), np.gradient(y), np.gradient(z)])
        t /= np.linalg.norm(t, axis=1)[:, None]
        return np.column_stack([node_x, y, z]), t

    def chord(self, dx, dy, dz=None):
        dz = 0.0 if dz is None else dz
        return np.sqrt(dx * dx + dy ** 2 + dz ** 2)

    @property
    def wire_visualization(self) -> dict | None:
        return {'show': True, 'radius': 0.02, 'color': [-1.0] * 4}  # the viewer shows the 3D line

    @property
    def dropper_visualization(self) -> dict:
        return {'show': True, 'drawSize': 0.01, 'color': [0.3, 0.3, 0.3, 1.0]}

    def add_node(self, mbs: exu.MainSystem, position, slope, initial: list[float] | None = None) -> int:
        return mbs.AddNode(eii.NodePointSlope1(referenceCoordinates=[*map(float, position), *map(float, slope)],
                                               initialCoordinates=initial if initial is not None else [0.0] * 6,
                                               visualization=_HIDDEN_NODE))

    def add_reference_node(self, mbs: exu.MainSystem, reference, initial) -> int:
        return mbs.AddNode(eii.NodePointSlope1(referenceCoordinates=[float(v) for v in reference],
                                               initialCoordinates=[float(v) for v in initial]))

    def add_element(self, mbs: exu.MainSystem, nodes: list[int], length: float, properties: dict,
                    visualization: dict | None = None) -> int:
        extra = {"visualization": visualization} if visualization is not None else {}
        return mbs.AddObject(eii.ObjectANCFCable(nodeNumbers=list(nodes), length=float(length), **properties, **extra))


SPATIAL = SpatialCable()
CABLES = {PLANAR.dimensions: PLANAR, SPATIAL.dimensions: SPATIAL}

__all__ = ["CABLES", "SPATIAL", "SpatialCable", "cable_element"]


def cable_element(dimensions: int) -> PlanarCable:
    """The cable element of a ``dimensions``-D line (2: :data:`PLANAR`, 3: :data:`SPATIAL`)."""
    return CABLES[dimensions]
