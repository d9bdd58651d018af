"""The 3D ANCF cable element (``ObjectANCFCable`` on ``NodePointSlope1`` nodes): its node layout
and the wire handles that know the lateral position.

A node carries six coordinates, position then slope: ``[x, y, z, x', y', z']`` (' = d/ds along the
reference arc). The cable has no torsion. Position along an element is the cubic Hermite
interpolation of the two nodes (the same shape functions as the planar cable,
:func:`pantocat.catenary.wire_point.hermite`), shape ``k`` acting on node ``k // 2``, on the
position (k even) or the slope (k odd) coordinate of each direction.
"""
from __future__ import annotations

from dataclasses import dataclass

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from .cable2d import PlanarCable, hermite
from .handles import WireHandles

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

    @property
    def positions(self) -> tuple[int, ...]:
        return self.X, self.Y, self.Z

    @property
    def lateral(self) -> tuple[int, int]:
        """The lateral field's coordinates of a node: value and slope."""
        return self.Z, self.Z_S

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
COORDINATES = SPATIAL.per_node   # per node
X, Y, Z = SPATIAL.X, SPATIAL.Y, SPATIAL.Z   # position coordinates
SLOPE = SPATIAL.X_S              # offset of the slope coordinates: x' = 3, y' = 4, z' = 5

__all__ = ["COORDINATES", "SLOPE", "SPATIAL", "SpatialCable", "WireHandles3D", "X", "Y", "Z", "coordinate_of",
           "hermite"]


def coordinate_of(shape: int, direction: int) -> tuple[int, int]:
    """(node 0 or 1 of the element, node coordinate) that Hermite shape ``shape`` (0-3) multiplies
    for ``direction`` (X, Y or Z)."""
    return shape // 2, direction + (SLOPE if shape % 2 else 0)


@dataclass
class WireHandles3D(WireHandles):
    """A 3D wire: also the lateral position of every node in the reference configuration."""

    reference_z: np.ndarray = None  # m
    cable: SpatialCable = SPATIAL

    def segment_at(self, x: float) -> tuple[int, float, float]:
        """(element index, xi in [0, 1], element length m) of the element that holds x; the length
        is the 3D chord of the reference shape."""
        i = int(np.searchsorted(self.node_x, x, side="right") - 1)
        i = min(max(i, 0), len(self.node_x) - 2)
        dx = self.node_x[i + 1] - self.node_x[i]
        chord = float(np.sqrt(dx * dx + (self.reference_y[i + 1] - self.reference_y[i]) ** 2
                              + (self.reference_z[i + 1] - self.reference_z[i]) ** 2))
        return i, float((x - self.node_x[i]) / dx), chord

    def chords(self) -> np.ndarray:
        """Reference length of every element (m)."""
        return np.sqrt(np.diff(self.node_x) ** 2 + np.diff(self.reference_y) ** 2 + np.diff(self.reference_z) ** 2)
