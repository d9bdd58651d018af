"""Pantograph model files (``models/pantographs/*.yaml``): the reader registry, and the
``type: lumped`` model (a chain of masses). ``type: multibody`` files are read by
:mod:`pantocat.config.multibody`; both are registered in :data:`PANTOGRAPH_READERS`.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from ..errors import ConfigError
from .fields import Provenance, Reader
from .multibody import read_multibody
from .registry import KINDS
from .variants import load_resolved
from .pantograph_base import HornModel, PantographModel, StripModel, read_aerodynamic, read_horns, read_strips
from .head_suspension import MechanicalHead, PneumaticHead, read_head_suspension

__all__ = ["HornModel", "LumpedMass", "LumpedPantograph", "PantographModel", "StripModel", "PANTOGRAPH_READERS",
           "load_pantograph", "pantograph_mapping", "read_pantograph", "register_reader"]


@dataclass(frozen=True)
class LumpedMass:
    name: str
    mass: float       # kg
    stiffness: float  # N/m, spring to the next mass down (the last: to the car roof)
    damping: float    # N s/m, in parallel with that spring
    stop_up: float | None = None    # m, free stroke of that link upwards before a bump stop
    stop_down: float | None = None  # m, free stroke downwards
    stop_stiffness: float = 0.0     # N/m


@dataclass(frozen=True)
class LumpedPantograph:
    """A chain of masses, head first, each hung on a spring–damper to the mass below it."""

    name: str
    file: str
    masses: tuple[LumpedMass, ...]
    static_uplift: float         # N, on the lowest mass
    aero_v2: float               # N/(m/s)^2 on the head
    aero_v1: float               # N/(m/s) on the head
    strips: tuple[StripModel, ...]
    # with a head suspension the first mass is the bow, shared equally by the strips, each strip on
    # its own head suspension to the second mass (the link spring of the first mass is unused)
    head_suspension: MechanicalHead | PneumaticHead | None = None
    type: str = "lumped"
    horns: HornModel | None = None  # 3D only
    strips_key = "strips"           # where the file lists its strips (PantographModel)
    horn_tube_keys = ("horns.tube_radius", "horns.contact")  # where a switch study asks for the horn tube
    provenance: dict[str, Provenance] = field(default_factory=dict, compare=False, repr=False)

    @property
    def horn_profile(self) -> HornModel | None:
        """The horns as contact geometry (3D), as for every kind (``PantographModel``)."""
        return self.horns

    def parts_3d_only(self) -> tuple[str, ...]:
        return ()  # masses on vertical coordinates: planar and 3D alike

    def aerodynamic_force(self, speed: float) -> float:
        """Aerodynamic uplift (N) at a train speed in m/s."""
        return self.aero_v2 * speed ** 2 + self.aero_v1 * speed



def read_lumped(data: dict, file: str) -> LumpedPantograph:
    r = Reader(file, data)
    name = r.string("name", default=Path(file).stem)
    r.string("description", default="")
    r.choice("type", ("lumped",))
    head = r.section("head_suspension", required=False)
    head_suspension = read_head_suspension(head) if head is not None else None
    masses = []
    for i, m in enumerate(r.sections("masses")):
        if i == 0 and head_suspension is not None:
            # the bow: carried by the head suspensions, so it has no link spring of its own
            masses.append(LumpedMass(name=m.string("name"), mass=m.parameter("mass", "kg", positive=True),
                                     stiffness=float("nan"), damping=0.0))
            m.finish()
            continue
        stop = m.section("stops", required=False)
        up = down = None
        kstop = 0.0
        if stop is not None:
            up = stop.quantity("up", "m", positive=True)
            down = stop.quantity("down", "m", positive=True)
            kstop = stop.parameter("stiffness", "N/m", positive=True)
            stop.finish()
        masses.append(LumpedMass(
            name=m.string("name"), mass=m.parameter("mass", "kg", positive=True),
            stiffness=m.parameter("stiffness", "N/m", minimum=0.0),
            damping=m.parameter("damping", "N*s/m", minimum=0.0),
            stop_up=up, stop_down=down, stop_stiffness=kstop))
        m.finish()
    uplift = r.parameter("static_uplift", "N", positive=True)
    a2, a1 = read_aerodynamic(r)
    strips = read_strips(r, "head")
    horns = read_horns(r, strips)
    r.finish()
    if head_suspension is not None and len(masses) < 2:
        r.error("masses", "a head suspension joins the bow (first mass) to the frame (second mass): give both")
    if masses and masses[-1].stiffness <= 0 and uplift > 0:
        r.error("masses", "the lowest mass needs a spring to the car roof (stiffness > 0)")
    r.raise_if_problems()
    return LumpedPantograph(name, file, tuple(masses), uplift, a2, a1, strips, head_suspension, horns=horns,
                            provenance=dict(r.provenance))


# one reader per model kind (``type:`` in the file); the kind's physics is registered under the
# same name in pantocat.pantograph.KINDS
PANTOGRAPH_READERS: dict[str, Callable[[dict, str], PantographModel]] = {
    "lumped": read_lumped,
    "multibody": read_multibody,
}


def register_reader(kind: str, reader: Callable[[dict, str], PantographModel]) -> None:
    """Read files with ``type: <kind>`` with ``reader(data, file)`` (``pantocat.pantograph.register_kind``
    registers a whole kind: this reader and its physics)."""
    PANTOGRAPH_READERS[kind] = reader


def read_pantograph(data: dict, file: str) -> PantographModel:
    kind = data.get("type", "lumped")
    reader = PANTOGRAPH_READERS.get(kind)
    if reader is None:
        r = Reader(file, data)
        r.error("type", f"got {kind!r}; allowed values: {', '.join(PANTOGRAPH_READERS)}")
        r.raise_if_problems()
    return reader(data, file)


def pantograph_mapping(path: str | Path) -> dict:
    """The YAML mapping of a pantograph file as read: a variant merged with its bases."""
    return load_resolved(path, KINDS["pantograph"]).data


def load_pantograph(path: str | Path) -> PantographModel:
    """Load and validate a pantograph model file of any supported type, a variant of another
    (``variant_of:``, :mod:`pantocat.config.variants`) merged with its base first."""
    resolved = load_resolved(path, KINDS["pantograph"])
    try:
        return read_pantograph(resolved.data, str(path))
    except ConfigError as exc:
        raise resolved.explain(exc) from None
