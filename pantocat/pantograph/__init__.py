"""Pantograph builders, one per model kind, and the physics a kind owns beyond its data.

:data:`KINDS` is the registry: a model's ``type`` (the same names as the readers in
:data:`pantocat.config.pantograph.PANTOGRAPH_READERS`) gives its builder and its static force law.
A new kind is one module with a builder plus one entry here.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import exudyn as exu

from ..config.pantograph import PantographModel
from .base import PantographHandles, StripHandles
from . import lumped, multibody
from .multibody import MultibodyHandles


@dataclass(frozen=True)
class PantographKind:
    """What the solvers need of a model kind."""

    # (mbs, model, *, name, x0, speed, head_height, keep, rail_level, dimensions) -> PantographHandles
    build: Callable[..., PantographHandles]
    # (model, speed m/s) -> N: the mean contact force the pantograph holds at that speed (force balance)
    mean_contact_force: Callable[[PantographModel, float], float]
    # (model) -> m: the strip height above the rail at the model's nominal working point
    nominal_height: Callable[[PantographModel], float]


KINDS: dict[str, PantographKind] = {
    # a lumped chain has no working height of its own: the EN 50318 contact wire height
    "lumped": PantographKind(lumped.build_lumped, lumped.mean_contact_force, lambda model: 5.3),
    "multibody": PantographKind(multibody.build_multibody, multibody.mean_contact_force,
                                lambda model: model.roof_height + model.nominal_working_height),
}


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
    return 3 if any(getattr(b, "flexible", None) is not None for b in getattr(model, "bodies", ())) else 2


def build_pantograph(mbs: exu.MainSystem, model: PantographModel, *, name: str, x0: float, speed: float,
                     head_height: float, keep: list, rail_level: float = 0.0, dimensions: int = 2) -> PantographHandles:
    """Add a pantograph of any registered kind to ``mbs``, strips at ``head_height`` in static
    equilibrium under its mean contact force. ``rail_level``: y of the rail (m; the contact wire's
    support level is y = 0), which fixes the working height of a multibody linkage.
    ``dimensions``: the simulation's (a multibody linkage is built of planar or 3D bodies; a
    lumped chain moves vertically in both)."""
    return kind_of(model).build(mbs, model, name=name, x0=x0, speed=speed, head_height=head_height, keep=keep,
                                rail_level=rail_level, dimensions=dimensions)


__all__ = ["KINDS", "MultibodyHandles", "PantographHandles", "PantographKind", "StripHandles", "build_pantograph",
           "kind_of", "mean_contact_force", "own_system_dimensions"]
