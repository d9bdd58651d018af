"""Pantograph builders, one per model kind, and what a kind answers beyond its data.

A model's ``type`` (the names of the readers in :data:`pantocat.config.pantograph.PANTOGRAPH_READERS`)
names its :class:`PantographKind` in :data:`KINDS`: its builder, its static force law, and the
questions solvers and studies ask of a kind (its working height, its head suspensions, its summary,
where its file keeps a record field, whether it is a linkage, in which dimensions it is built on its
own, whether it draws its own 3D head).
:func:`register_kind` adds a kind, reader and physics, from outside the package.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Protocol, runtime_checkable

import exudyn as exu

from ..config.head_suspension import MechanicalHead, PneumaticHead
from ..config.pantograph import PantographModel, register_reader
from .base import PantographHandles, StripHandles
from . import lumped, multibody
from .multibody import MultibodyHandles


@dataclass(frozen=True)
class HeadSeat:
    """A strip's head suspension as a study sees it: the suspension, the static force it carries
    (N), where the model file gives it (the prefix of its keys) and where its record does."""

    strip: str
    suspension: MechanicalHead | PneumaticHead
    static_force: float
    key: str
    path: str  # its record's path, as a study varies it (``pantograph.<path>.stiffness``)


@runtime_checkable
class PantographKind(Protocol):
    """What pantocat asks of a pantograph model kind (the ``type:`` of its file)."""

    # a multibody linkage: the static force over its working range and the modes of its flexible
    # bodies are computed for it (``pantocat static-force``, ``pantocat modes``)
    linkage: bool
    # does its builder draw its strips and horns in 3D itself (else the 3D run draws the strips)?
    draws_own_head: bool

    def build(self, mbs: exu.MainSystem, model: PantographModel, *, name: str, x0: float, speed: float,
              head_height: float, keep: list, rail_level: float = 0.0, dimensions: int = 2) -> PantographHandles:
        """The pantograph in ``mbs``, strips at ``head_height`` in static equilibrium under its mean
        contact force (:func:`build_pantograph` says what the arguments mean)."""

    def mean_contact_force(self, model: PantographModel, speed: float) -> float:
        """Force balance: the mean contact force (N) the pantograph holds at ``speed`` (m/s)."""

    def nominal_height(self, model: PantographModel) -> float:
        """The strip height above the rail (m) at the model's nominal working point."""

    def own_system_dimensions(self, model: PantographModel) -> int:
        """2 or 3: the dimensions of the pantograph built in a system of its own (a co-simulation's
        pantograph side, the FRF rig), which meets the line only at its strips."""

    def head_suspensions(self, model: PantographModel) -> tuple[HeadSeat, ...]:
        """The head suspension of each strip, where the model has them (empty: none)."""

    def summary(self, model: PantographModel) -> list[str]:
        """What ``pantocat check`` says of the model's make-up (masses, bodies, ...), one line each."""

    def file_keys(self, model: PantographModel, fields: list[str]) -> list[str]:
        """The keys, in the model's file, of the value at the record's ``fields`` (a study's
        parameter path after ``pantograph.``): where an optimised design is written back."""


@dataclass(frozen=True)
class Kind:
    """A :class:`PantographKind` made of its answers (the shipped kinds; a plug-in may use any
    object with them)."""

    build: Callable[..., PantographHandles]
    mean_contact_force: Callable[[PantographModel, float], float]
    nominal_height: Callable[[PantographModel], float]
    own_system_dimensions: Callable[[PantographModel], int]
    head_suspensions: Callable[[PantographModel], tuple[HeadSeat, ...]]
    summary: Callable[[PantographModel], list[str]]
    file_keys: Callable[[PantographModel, list[str]], list[str]]
    linkage: bool = False
    draws_own_head: bool = False


_AERO_KEYS = {"aero_v2": ["aerodynamic", "v2_coefficient"], "aero_v1": ["aerodynamic", "v1_coefficient"]}


def _lumped_seats(model) -> tuple[HeadSeat, ...]:
    if model.head_suspension is None:
        return ()
    share = model.static_uplift / len(model.strips)  # the bow's uplift shared equally by the strips
    return tuple(HeadSeat(s.name, model.head_suspension, share, "head_suspension", "head_suspension")
                 for s in model.strips)


def _lumped_summary(model) -> list[str]:
    lines = ["masses " + ", ".join(f"{m.name} {m.mass:g} kg" for m in model.masses)
             + f" (total {sum(m.mass for m in model.masses):g} kg)"]
    if model.head_suspension is not None:
        lines.append(f"head suspension: {type(model.head_suspension).__name__}")
    return lines


def _multibody_seats(model) -> tuple[HeadSeat, ...]:
    share = model.static_uplift / len(model.strip_bodies)
    # a suspension also carries its strip's weight (and the carrier's, on a bushing)
    return tuple(HeadSeat(s.name, s.suspension, share + s.moving_mass * 9.81, f"head.strips[{i}].suspension",
                          f"strip_bodies.{s.name}.suspension") for i, s in enumerate(model.strip_bodies))


def _multibody_summary(model) -> list[str]:
    flexible = [b.name for b in model.bodies if b.flexible is not None]
    return [f"{len(model.bodies)} bodies ({sum(b.mass for b in model.bodies):.1f} kg), {len(model.joints)} "
            f"joints" + (f"; flexible: {', '.join(flexible)} (3D)" if flexible else "")]


def _record_keys(model, fields: list[str]) -> list[str]:
    """The file's keys are the record's fields but for the aerodynamic coefficients."""
    return _AERO_KEYS.get(fields[0], fields[:1]) + fields[1:]


def _multibody_keys(model, fields: list[str]) -> list[str]:
    if fields[:1] == ["strip_bodies"]:  # the record's strip bodies are the file's head.strips
        return ["head", "strips"] + fields[1:]
    return _record_keys(model, fields)


KINDS: dict[str, PantographKind] = {
    "lumped": Kind(lumped.build_lumped, lumped.mean_contact_force,
                   # a lumped chain has no working height of its own: the EN 50318 contact wire height
                   nominal_height=lambda model: 5.3,
                   own_system_dimensions=lambda model: 2,  # masses on vertical coordinates
                   head_suspensions=_lumped_seats, summary=_lumped_summary,
                   file_keys=_record_keys),
    "multibody": Kind(multibody.build_multibody, multibody.mean_contact_force,
                      nominal_height=lambda model: model.roof_height + model.nominal_working_height,
                      # flexible (Craig-Bampton) bodies exist in the 3D linkage only
                      own_system_dimensions=lambda model: 3 if model.parts_3d_only() else 2,
                      head_suspensions=_multibody_seats, summary=_multibody_summary, file_keys=_multibody_keys,
                      linkage=True, draws_own_head=True),
}


def register_kind(name: str, kind: PantographKind, reader: Callable[[dict, str], PantographModel]) -> None:
    """Add a pantograph kind: files with ``type: <name>`` are read by ``reader(data, file)`` (a
    record satisfying :class:`~pantocat.config.pantograph.PantographModel`, its ``type`` ``name``)
    and built and asked by ``kind``. Every solver whose ``SolverSpec`` takes any kind runs it."""
    missing = [m for m in ("linkage", "draws_own_head", "build", "mean_contact_force", "nominal_height",
                           "own_system_dimensions", "head_suspensions", "summary", "file_keys")
               if not hasattr(kind, m)]
    if missing:
        raise TypeError(f"pantograph kind {name!r} lacks {', '.join(missing)} (see PantographKind)")
    register_reader(name, reader)
    KINDS[name] = kind


def kind_of(model: PantographModel) -> PantographKind:
    try:
        return KINDS[model.type]
    except KeyError:
        raise ValueError(f"unknown pantograph type {model.type!r}; known: {', '.join(KINDS)}") from None


def mean_contact_force(model: PantographModel, speed: float) -> float:
    """Force balance: the mean contact force (N) of ``model`` at ``speed`` (m/s)."""
    return kind_of(model).mean_contact_force(model, speed)


def own_system_dimensions(model: PantographModel) -> int:
    """The dimensions of a pantograph built in a system of its own (a co-simulation's pantograph
    side, the FRF rig), which meets the line only at its strips: 3 when it has flexible
    (Craig-Bampton) bodies, which exist in the 3D linkage only, else planar."""
    return kind_of(model).own_system_dimensions(model)


def build_pantograph(mbs: exu.MainSystem, model: PantographModel, *, name: str, x0: float, speed: float,
                     head_height: float, keep: list, rail_level: float = 0.0, dimensions: int = 2) -> PantographHandles:
    """Add a pantograph of any registered kind to ``mbs``, strips at ``head_height`` in static
    equilibrium under its mean contact force. ``rail_level``: y of the rail (m; the contact wire's
    support level is y = 0), which fixes the working height of a multibody linkage.
    ``dimensions``: the simulation's (a multibody linkage is built of planar or 3D bodies; a
    lumped chain moves vertically in both)."""
    return kind_of(model).build(mbs, model, name=name, x0=x0, speed=speed, head_height=head_height, keep=keep,
                                rail_level=rail_level, dimensions=dimensions)


__all__ = ["HeadSeat", "KINDS", "Kind", "MultibodyHandles", "PantographHandles", "PantographKind", "StripHandles",
           "build_pantograph", "kind_of", "mean_contact_force", "own_system_dimensions", "register_kind"]
