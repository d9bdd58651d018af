"""What every pantograph model record shares, whatever its fidelity: the :class:`PantographModel`
protocol that solvers, studies and post-processing rely on, the strip record and the readers of
the parts every model file has (strips, aerodynamic uplift)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from .fields import Provenance, Reader


class PantographModel(Protocol):
    """A pantograph model read from its file (``type: lumped``, ``type: multibody``, ...).

    The physics that needs more than data (the static contact force of a linkage, the Exudyn
    items) lives in the pantograph layer's kind registry (:mod:`pantocat.pantograph`)."""

    name: str
    file: str
    type: str
    provenance: dict[str, Provenance]

    @property
    def strips(self) -> tuple["StripModel", ...]: ...

    def aerodynamic_force(self, speed: float) -> float: ...


@dataclass(frozen=True)
class StripModel:
    """A contact strip: where it sits along the track relative to the pantograph's position."""

    name: str
    x_offset: float  # m, + ahead in the running direction


def read_strips(r: Reader, default_name: str = "strip") -> tuple[StripModel, ...]:
    strips = []
    for s in r.sections("strips", required=False):
        strips.append(StripModel(s.string("name"), s.quantity("x_offset", "m", default=0.0)))
        s.finish()
    names = [s.name for s in strips]
    if len(set(names)) != len(names):
        r.error("strips", f"strip names must be unique, got {names}")
    return tuple(strips) or (StripModel(default_name, 0.0),)


def read_aerodynamic(r: Reader) -> tuple[float, float]:
    """Aerodynamic uplift F = a v^2 + b v on the head: (a, b) in SI units, zero when absent."""
    aero = r.section("aerodynamic", required=False)
    if aero is None:
        return 0.0, 0.0
    a2 = aero.parameter("v2_coefficient", "N*s**2/m**2", default=0.0)
    a1 = aero.parameter("v1_coefficient", "N*s/m", default=0.0)
    aero.finish()
    return a2, a1
