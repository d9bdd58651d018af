"""The records a catenary builder returns: Exudyn indices of the wires, droppers and supports,
read by the contact, the solvers and post-processing."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..config.catenary import CatenaryModel
from .cable2d import PLANAR, PlanarCable
from .geometry import LineGeometry


@dataclass
class WireHandles:
    """Exudyn indices of one wire, in order along the line."""

    name: str
    nodes: list[int]
    elements: list[int]
    node_x: np.ndarray
    height: float          # m, support level of the wire
    reference_y: np.ndarray  # m, height of each node in the reference configuration
    cable: PlanarCable = PLANAR  # the element kind: its coordinate layout and shape functions
    reference_z: np.ndarray | None = None  # m, lateral position of each node (a cable with a lateral field)

    def segment_at(self, x: float) -> tuple[int, float, float]:
        """(element index along the wire, xi in [0, 1], element length m) of the element that holds x."""
        i = int(np.searchsorted(self.node_x, x, side="right") - 1)
        i = min(max(i, 0), len(self.node_x) - 2)
        # elements are chords of the reference shape; the local coordinate is along the chord
        dx = self.node_x[i + 1] - self.node_x[i]
        z = self.reference_z
        chord = float(self.cable.chord(dx, self.reference_y[i + 1] - self.reference_y[i],
                                       None if z is None else z[i + 1] - z[i]))
        return i, float((x - self.node_x[i]) / dx), chord

    def chords(self) -> np.ndarray:
        """Reference length of every element (m): the chords of the reference shape."""
        z = self.reference_z
        return self.cable.chord(np.diff(self.node_x), np.diff(self.reference_y), None if z is None else np.diff(z))

    def element_at(self, x: float) -> tuple[int, float]:
        """(Exudyn object index, local position in m) of the cable element that holds x."""
        i, xi, chord = self.segment_at(x)
        return self.elements[i], xi * chord


@dataclass
class SupportHandles:
    x: float
    node: int
    spring: int
    preload_load: int


@dataclass
class LateralHold:
    """A lateral spring on a wire's z at a support: a registration arm (CW) or a messenger clamp."""

    x: float
    node: int
    spring: int
    z: float  # m, the stagger it holds the wire at


@dataclass
class DropperHandles:
    x: float
    span: int
    connector: int
    cw_node: int
    mw_node: int


@dataclass
class CatenaryHandles:
    """What :func:`build_catenary` created; post-processing and contact look things up here."""

    model: CatenaryModel
    geometry: LineGeometry
    contact_wire: WireHandles
    messenger_wire: WireHandles | None
    droppers: list[DropperHandles]
    steady_arms: list[SupportHandles]
    messenger_supports: list[SupportHandles]
    probe_markers: list[int]
    probe_loads: list[int]
    ground_coordinate_marker: int
    keep_alive: list = field(default_factory=list, repr=False)  # symbolic user functions: must outlive the system
    # the lateral holds at the supports (a cable with a lateral field only)
    registration_arms: list[LateralHold] = field(default_factory=list)
    messenger_holds: list[LateralHold] = field(default_factory=list)

    @property
    def dimensions(self) -> int:
        return self.contact_wire.cable.dimensions
