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

    def segment_at(self, x: float) -> tuple[int, float, float]:
        """(element index along the wire, xi in [0, 1], element length m) of the element that holds x."""
        i = int(np.searchsorted(self.node_x, x, side="right") - 1)
        i = min(max(i, 0), len(self.node_x) - 2)
        # elements are chords of the reference shape; the local coordinate is along the chord
        dx = self.node_x[i + 1] - self.node_x[i]
        chord = float(np.hypot(dx, self.reference_y[i + 1] - self.reference_y[i]))
        return i, float((x - self.node_x[i]) / dx), chord

    def chords(self) -> np.ndarray:
        """Reference length of every element (m): the chords of the reference shape."""
        return np.hypot(np.diff(self.node_x), np.diff(self.reference_y))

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
