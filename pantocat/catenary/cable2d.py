"""The planar cable element: Exudyn's ``ObjectANCFCable2D`` on ``NodePoint2DSlope1`` nodes.

This module owns the element's coordinate layout and its shape functions; the rest of pantocat
asks it where a node's height or slope lives (``PLANAR.Y``, ``PLANAR.vertical``) instead of
spelling out indices, so a 3D cable element (``ObjectANCFCable`` on ``NodePoint3DSlope1``, six
coordinates per node) is a second element object with the same attributes, not a change in the
builders, the contact and the solvers.

Node coordinates: position (x, y) and slope (dx/ds, dy/ds); along an element, every field is the
cubic Hermite interpolation of its value and slope at the two nodes (shape function k acts on
node k // 2, on the value for even k and on the slope for odd k).
"""
from __future__ import annotations

from dataclasses import dataclass

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

_HIDDEN_NODE = {'show': False, 'drawSize': -1.0, 'color': [-1.0] * 4}


def hermite(xi, length):
    """Cubic Hermite shape functions at xi in [0, 1] of an element (or interval) of ``length``, and
    their first and second derivatives d/dxi: three 4-tuples (value 0, slope 0, value 1, slope 1).
    Works on floats (the hot path) and on broadcasting numpy arrays."""
    x2, x3 = xi * xi, xi * xi * xi
    s = (1 - 3 * x2 + 2 * x3, length * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, length * (-x2 + x3))
    ds = (-6 * xi + 6 * x2, length * (1 - 4 * xi + 3 * x2), 6 * xi - 6 * x2, length * (-2 * xi + 3 * x2))
    dds = (-6 + 12 * xi, length * (-4 + 6 * xi), 6 - 12 * xi, length * (-2 + 6 * xi))
    return s, ds, dds


@dataclass(frozen=True)
class PlanarCable:
    """Coordinate layout and Exudyn items of the planar ANCF cable."""

    name: str = "planar ANCF cable"
    coordinates: tuple[str, ...] = ("x", "y", "dx/ds", "dy/ds")
    X: int = 0        # along the track
    Y: int = 1        # vertical
    X_S: int = 2      # slope of x along the cable
    Y_S: int = 3      # slope of y

    dimensions: int = 2   # of the space the wire moves in

    @property
    def per_node(self) -> int:
        return len(self.coordinates)

    @property
    def lateral(self) -> tuple[int, int] | None:
        """The lateral field's coordinates of a node (None: the wire has no lateral motion)."""
        return None

    @property
    def vertical(self) -> tuple[int, int]:
        """The vertical field's coordinates of a node: value and slope."""
        return self.Y, self.Y_S

    @property
    def positions(self) -> tuple[int, ...]:
        """A node's position coordinates (where a lumped mass acts)."""
        return self.X, self.Y

    @property
    def along(self) -> tuple[int, int]:
        """The along-track field's coordinates of a node: value and slope."""
        return self.X, self.X_S

    def shape_coordinates(self, field: tuple[int, int]) -> tuple[int, int, int, int]:
        """Node coordinate each of the four shape functions of ``field`` (value, slope) acts on."""
        return field[0], field[1], field[0], field[1]

    def element_dofs(self, n_nodes: int, field: tuple[int, int]) -> np.ndarray:
        """(element, 4) indices of ``field``'s value and slope at both nodes of every element, in a
        wire's coordinate vector (``per_node`` coordinates per node, in node order)."""
        local = np.array([field[0], field[1], self.per_node + field[0], self.per_node + field[1]])
        return self.per_node * np.arange(n_nodes - 1)[:, None] + local[None, :]

    def reference_nodes(self, node_x: np.ndarray, y: np.ndarray, z: np.ndarray | None = None):
        """(positions, unit tangents), each (node, 2), of a wire laid through (x, y) at its nodes:
        the tangent from the central differences (``z`` is ignored: a planar wire has none)."""
        dx, dy = np.gradient(node_x), np.gradient(y)
        norm = np.hypot(dx, dy)
        return np.column_stack([node_x, y]), np.column_stack([dx / norm, dy / norm])

    def chord(self, dx, dy, dz=None):
        """Length (m) of the chord with components (dx, dy): floats or arrays."""
        return np.hypot(dx, dy)

    @property
    def wire_visualization(self) -> dict | None:
        """How the viewer draws a wire's elements (None: Exudyn's default; the planar run is
        viewed through its picture files)."""
        return None

    @property
    def dropper_visualization(self) -> dict:
        return {'show': False, 'drawSize': -1.0, 'color': [-1.0] * 4}

    def index(self, node: int | np.ndarray, coordinate: int):
        """Index of a node's coordinate in a wire's coordinate vector."""
        return self.per_node * node + coordinate

    # -- Exudyn items -----------------------------------------------------------------------
    def add_node(self, mbs: exu.MainSystem, position: tuple[float, float], slope: tuple[float, float],
                 initial: list[float] | None = None) -> int:
        return mbs.AddNode(eii.NodePoint2DSlope1(
            referenceCoordinates=[float(position[0]), float(position[1]), float(slope[0]), float(slope[1])],
            initialCoordinates=initial if initial is not None else [0.0] * self.per_node,
            visualization=_HIDDEN_NODE))

    def add_reference_node(self, mbs: exu.MainSystem, reference, initial) -> int:
        """A bare node (no drawing) with the given reference and initial coordinates."""
        return mbs.AddNode(eii.NodePoint2DSlope1(referenceCoordinates=[float(v) for v in reference],
                                                 initialCoordinates=[float(v) for v in initial]))

    def add_element(self, mbs: exu.MainSystem, nodes: list[int], length: float, properties: dict,
                    visualization: dict | None = None) -> int:
        """One cable element; ``properties`` are the ObjectANCFCable2D parameters other than nodes
        and length (massPerLength, bendingStiffness, axialStiffness, ..., referenceAxialStrain)."""
        extra = {"visualization": visualization} if visualization is not None else {}
        return mbs.AddObject(eii.ObjectANCFCable2D(nodeNumbers=list(nodes), length=float(length), **properties, **extra))

    @staticmethod
    def element_properties(obj: dict) -> dict:
        """The cable parameters of an element read back with ``mbs.GetObject``."""
        keys = ("massPerLength", "bendingStiffness", "axialStiffness", "bendingDamping", "axialDamping",
                "referenceAxialStrain")
        return {k: obj[k] for k in keys}


PLANAR = PlanarCable()
