"""What every pantograph model record shares, whatever its fidelity: the :class:`PantographModel`
protocol that solvers, studies and post-processing rely on, the strip record and the readers of
the parts every model file has (strips, aerodynamic uplift)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from .fields import Provenance, Reader
from .three_d import TubeContactLaw, read_tube_contact


class PantographModel(Protocol):
    """A pantograph model read from its file (``type: lumped``, ``type: multibody``, ...).

    The physics that needs more than data (the static contact force of a linkage, the Exudyn
    items) lives in the pantograph layer's kind registry (:mod:`pantocat.pantograph`)."""

    name: str
    file: str
    type: str
    provenance: dict[str, Provenance]
    strips_key: str   # where its file lists the strips (``strips``, ``head.strips``): messages name it

    @property
    def strips(self) -> tuple["StripModel", ...]: ...

    def aerodynamic_force(self, speed: float) -> float: ...

    @property
    def horn_profile(self) -> "HornModel | None":
        """The horns as contact geometry of a 3D head (None: the bow ends with the strips)."""

    def parts_3d_only(self) -> tuple[str, ...]:
        """The parts a planar builder cannot carry (flexible bodies), by name; empty: none."""


@dataclass(frozen=True)
class StripModel:
    """A contact strip: where it sits along the track relative to the pantograph's position."""

    name: str
    x_offset: float  # m, + ahead in the running direction
    length: float | None = None  # m, working length across the track (3D only; None: not given)
    crown: float = 0.0           # m, 3D profile: the strip ends lie this much below its centre (parabola)


@dataclass(frozen=True)
class HornModel:
    """The horns of a bow (3D only): beyond each strip's working length the head surface falls
    linearly by ``drop`` until the bow ends at +-``bow_width``/2."""

    bow_width: float  # m, across the horn tips
    drop: float       # m, fall of the horn surface from the strip end to the horn tip
    tube_radius: float | None = None  # m, the horn as a tube around its centreline (a switch's contact)
    contact: TubeContactLaw | None = None  # the wire-on-horn penalty law (stiffer than the strip's)


def read_strips(r: Reader, default_name: str = "strip") -> tuple[StripModel, ...]:
    strips = []
    for s in r.sections("strips", required=False):
        strips.append(StripModel(s.string("name"), s.quantity("x_offset", "m", default=0.0),
                                 length=s.parameter("length", "m", default=None, positive=True),
                                 crown=s.parameter("crown", "m", default=0.0, minimum=0.0)))
        s.finish()
    names = [s.name for s in strips]
    if len(set(names)) != len(names):
        r.error("strips", f"strip names must be unique, got {names}")
    return tuple(strips) or (StripModel(default_name, 0.0),)


def read_horns(r: Reader, strips: tuple[StripModel, ...]) -> HornModel | None:
    """``horns: {bow_width: ..., drop: ..., tube_radius: ..., contact: {...}}`` (3D only; absent: the
    bow ends with the strips; ``tube_radius`` and ``contact``: the horn as a tube, for a switch)."""
    h = r.section("horns", required=False)
    if h is None:
        return None
    horns = HornModel(h.parameter("bow_width", "m", positive=True), h.parameter("drop", "m", positive=True),
                      h.parameter("tube_radius", "m", default=None, positive=True), read_tube_contact(h))
    h.finish()
    longest = max((s.length for s in strips if s.length is not None), default=0.0)
    if horns.bow_width == horns.bow_width and horns.bow_width <= longest:
        h.error("bow_width", f"{horns.bow_width:g} m: the bow across the horns must be wider than the strips' "
                             f"working length ({longest:g} m)")
    return horns


def read_aerodynamic(r: Reader) -> tuple[float, float]:
    """Aerodynamic uplift F = a v^2 + b v on the head: (a, b) in SI units, zero when absent."""
    aero = r.section("aerodynamic", required=False)
    if aero is None:
        return 0.0, 0.0
    a2 = aero.parameter("v2_coefficient", "N*s**2/m**2", default=0.0)
    a1 = aero.parameter("v1_coefficient", "N*s/m", default=0.0)
    aero.finish()
    return a2, a1
