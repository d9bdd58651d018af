"""Pantograph builders, one per model kind, and what a kind answers beyond its data.

A model's ``type`` (the names of the readers in :data:`pantocat.config.pantograph.PANTOGRAPH_READERS`)
names its :class:`PantographKind` in :data:`KINDS`: its builder, its static force law, and the
questions solvers and studies ask of a kind (its working height, its head suspensions, whether it
is a linkage, in which dimensions it is built on its own, whether it draws its own 3D head).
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
    (N) and where the model file gives it (the prefix of its keys)."""

    strip: str
    suspension: MechanicalHead | PneumaticHead
    static_force: float
    key: str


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


class _Lumped:
    linkage = False
    draws_own_head = False
    build = staticmethod(lumped.build_lumped)
    mean_contact_force = staticmethod(lumped.mean_contact_force)

    @staticmethod
    def nominal_height(model) -> float:
        return 5.3  # a lumped chain has no working height of its own: the EN 50318 contact wire height

    @staticmethod
    def own_system_dimensions(model) -> int:
        return 2  # masses on vertical coordinates

    @staticmethod
    def head_suspensions(model) -> tuple[HeadSeat, ...]:
        if model.head_suspension is None:
            return ()
        share = model.static_uplift / len(model.strips)  # the bow's uplift shared equally by the strips
        return tuple(HeadSeat(s.name, model.head_suspension, share, "head_suspension") for s in model.strips)


class _Multibody:
    linkage = True
    draws_own_head = True
    build = staticmethod(multibody.build_multibody)
    mean_contact_force = staticmethod(multibody.mean_contact_force)

    @staticmethod
    def nominal_height(model) -> float:
        return model.roof_height + model.nominal_working_height

    @staticmethod
    def own_system_dimensions(model) -> int:
        # flexible (Craig-Bampton) bodies exist in the 3D linkage only
        return 3 if any(b.flexible is not None for b in model.bodies) else 2

    @staticmethod
    def head_suspensions(model) -> tuple[HeadSeat, ...]:
        share = model.static_uplift / len(model.strip_bodies)
        # a suspension also carries its strip's weight (and the carrier's, on a bushing)
        return tuple(HeadSeat(s.name, s.suspension, share + s.moving_mass * 9.81, f"head.strips[{i}].suspension")
                     for i, s in enumerate(model.strip_bodies))


KINDS: dict[str, PantographKind] = {"lumped": _Lumped(), "multibody": _Multibody()}


def register_kind(name: str, kind: PantographKind, reader: Callable[[dict, str], PantographModel]) -> None:
    """Add a pantograph kind: files with ``type: <name>`` are read by ``reader(data, file)`` (a
    record satisfying :class:`~pantocat.config.pantograph.PantographModel`, its ``type`` ``name``)
    and built and asked by ``kind``. Every solver whose ``SolverSpec`` takes any kind runs it."""
    missing = [m for m in ("linkage", "draws_own_head", "build", "mean_contact_force", "nominal_height",
                           "own_system_dimensions", "head_suspensions") if not hasattr(kind, m)]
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


__all__ = ["HeadSeat", "KINDS", "MultibodyHandles", "PantographHandles", "PantographKind", "StripHandles",
           "build_pantograph", "kind_of", "mean_contact_force", "own_system_dimensions", "register_kind"]
