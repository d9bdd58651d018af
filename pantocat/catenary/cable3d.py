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

import numpy as np

from .builder import WireHandles
from .wire_point import hermite

COORDINATES = 6                  # per node
X, Y, Z = 0, 1, 2                # position coordinates
SLOPE = 3                        # offset of the slope coordinates: x' = 3, y' = 4, z' = 5

__all__ = ["COORDINATES", "X", "Y", "Z", "SLOPE", "WireHandles3D", "coordinate_of", "hermite"]


def coordinate_of(shape: int, direction: int) -> tuple[int, int]:
    """(node 0 or 1 of the element, node coordinate) that Hermite shape ``shape`` (0-3) multiplies
    for ``direction`` (X, Y or Z)."""
    return shape // 2, direction + (SLOPE if shape % 2 else 0)


@dataclass
class WireHandles3D(WireHandles):
    """A 3D wire: also the lateral position of every node in the reference configuration."""

    reference_z: np.ndarray = None  # m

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
