"""Catenary model files (``models/catenaries/*.yaml``) → :class:`CatenaryModel` in SI units."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .fields import PROVENANCE_LABELS, Provenance, Reader, load_yaml_file

CATENARY_TYPES = ("simple", "trolley")
TENSIONING = ("balance_weight", "fixed_anchor")


@dataclass(frozen=True)
class WireModel:
    """A pre-tensioned wire (contact or messenger), SI units."""

    mass_per_length: float      # kg/m
    tension: float              # N
    axial_stiffness: float      # N (EA)
    bending_stiffness: float    # N m^2 (EI)
    axial_damping: float        # N s (force per axial strain rate)
    bending_damping: float      # N m^2 s
    tensioning: tuple[str, str]  # (left end, right end): balance_weight | fixed_anchor

    @property
    def wave_speed(self) -> float:
        """Transverse wave speed sqrt(T / rho A) in m/s."""
        return (self.tension / self.mass_per_length) ** 0.5


@dataclass(frozen=True)
class DropperModel:
    """Droppers: tension-only springs. Stiffness and mass are given per dropper (``stiffness``,
    ``mass``) or per unit length (``axial_stiffness`` EA, ``mass_per_length``), then scaled by
    each dropper's length."""

    stiffness: float | None           # N/m in tension, zero in compression
    axial_stiffness: float | None     # N (EA): stiffness EA / length
    damping: float                    # N s/m (acts only while taut)
    mass: float | None                # kg, split half to each clamp
    mass_per_length: float | None     # kg/m
    clamp_mass_contact_wire: float    # kg
    clamp_mass_messenger_wire: float  # kg

    def stiffness_of(self, length: np.ndarray) -> np.ndarray:
        length = np.asarray(length, dtype=float)
        if self.stiffness is not None:
            return np.full_like(length, self.stiffness)
        return self.axial_stiffness / length

    def mass_of(self, length: np.ndarray) -> np.ndarray:
        length = np.asarray(length, dtype=float)
        if self.mass is not None:
            return np.full_like(length, self.mass)
        return self.mass_per_length * length


@dataclass(frozen=True)
class SupportModel:
    """A vertical elastic support at a pole: messenger support or steady arm."""

    stiffness: float  # N/m
    damping: float    # N s/m
    mass: float       # kg
    lateral_stiffness: float | None = None  # N/m, 3D only: holds the wire laterally (None: not given)


@dataclass(frozen=True)
class LateralLayout:
    """3D-only data of a line: the lateral position z (m, + right looking in the running direction)
    of each wire at every support, and the lateral stiffness of the holds there."""

    contact_wire: tuple[float, ...]            # m, one per support
    messenger_wire: tuple[float, ...] | None   # m, one per support (None: no messenger)
    given: bool = False                        # False: no stagger in the file (zero everywhere)


@dataclass(frozen=True)
class CatenaryModel:
    name: str
    file: str
    type: str                                    # simple | trolley
    span_lengths: tuple[float, ...]              # m
    dropper_positions: tuple[tuple[float, ...], ...]  # m from each span's first support
    presag_at_droppers: tuple[tuple[float, ...], ...]  # m, positive downwards
    encumbrance: float                           # m, MW above CW at the supports
    contact_wire_height: float                   # m, CW above the rail at the supports (y = 0 here)
    stagger: float                               # m, largest |CW stagger| (details: ``lateral``)
    contact_wire: WireModel
    messenger_wire: WireModel | None
    droppers: DropperModel | None
    messenger_supports: SupportModel | None
    steady_arms: SupportModel
    element_length: float                        # m, target FE element length
    support_grading: float                       # m, first element next to a support (0: none)
    gravity: float = 9.81
    lateral: LateralLayout | None = None         # 3D only (catenary/lateral.py); ignored in 2D
    provenance: dict[str, Provenance] = field(default_factory=dict, compare=False, repr=False)

    @property
    def support_x(self) -> tuple[float, ...]:
        xs = [0.0]
        for length in self.span_lengths:
            xs.append(xs[-1] + length)
        return tuple(xs)

    @property
    def length(self) -> float:
        return sum(self.span_lengths)

    @property
    def has_messenger(self) -> bool:
        return self.type == "simple"


def _wire(r: Reader | None) -> WireModel | None:
    if r is None:
        return None
    t = r.section("tensioning")
    ends = ("balance_weight", "fixed_anchor")
    if t is not None:
        ends = (t.choice("left", TENSIONING), t.choice("right", TENSIONING))
        t.finish()
    w = WireModel(
        mass_per_length=r.parameter("mass_per_length", "kg/m", positive=True),
        tension=r.parameter("tension", "N", positive=True),
        axial_stiffness=r.parameter("axial_stiffness", "N", positive=True),
        bending_stiffness=r.parameter("bending_stiffness", "N*m**2", minimum=0.0),
        axial_damping=r.parameter("axial_damping", "N*s", minimum=0.0),
        bending_damping=r.parameter("bending_damping", "N*m**2*s", minimum=0.0),
        tensioning=ends,
    )
    r.finish()
    return w


read_wire = _wire  # a wire's data, also for a switch's turnout wire (config/switch.py)


def _support(r: Reader | None) -> SupportModel | None:
    if r is None:
        return None
    s = SupportModel(stiffness=r.parameter("stiffness", "N/m", positive=True),
                     damping=r.parameter("damping", "N*s/m", minimum=0.0),
                     mass=r.parameter("mass", "kg", minimum=0.0),
                     lateral_stiffness=r.parameter("lateral_stiffness", "N/m", default=None, positive=True))
    r.finish()
    return s


def _read_spans(r: Reader) -> list[float]:
    spans = r.section("spans")
    span_lengths: list[float] = []
    if spans is None:
        return span_lengths
    if spans.has("lengths"):
        span_lengths = spans.quantity_list("lengths", "m", positive=True)
        if not span_lengths:
            spans.error("lengths", "needs at least one span")
        if spans.has("count") or spans.has("length"):
            spans.error(None, "give either 'lengths' or 'count' with 'length', not both")
    else:
        count = spans.integer("count", minimum=1)
        length = spans.parameter("length", "m", positive=True)
        span_lengths = [length] * max(count, 0)
    spans.finish()
    return span_lengths


def _read_dropper_positions(d: Reader, r: Reader, file: str, span_lengths: list[float]) -> list[tuple[float, ...]]:
    if d.has("positions_per_span"):
        raw = d.data["positions_per_span"]
        if not isinstance(raw, list) or len(raw) != len(span_lengths):
            d.error("positions_per_span", f"expected one list per span ({len(span_lengths)} lists)")
            return [()] * len(span_lengths)
        sub = Reader(file, {f"{i}": v for i, v in enumerate(raw)}, d.key_path("positions_per_span"),
                     r.problems, r.provenance)
        return [tuple(sub.quantity_list(f"{i}", "m", minimum=0.0)) for i in range(len(raw))]
    pos = tuple(d.quantity_list("positions", "m", minimum=0.0))
    return [pos] * len(span_lengths)


def _read_dropper_model(d: Reader) -> DropperModel:
    k = ea = m = rho = None
    if d.has("axial_stiffness"):
        ea = d.parameter("axial_stiffness", "N", positive=True)
    if d.has("stiffness") or ea is None:
        k = d.parameter("stiffness", "N/m", positive=True)
    if (k is None) == (ea is None):
        d.error(None, "give either 'stiffness' (N/m per dropper) or 'axial_stiffness' (EA in N), not both")
    if d.has("mass_per_length"):
        rho = d.parameter("mass_per_length", "kg/m", minimum=0.0)
    if d.has("mass") or rho is None:
        m = d.parameter("mass", "kg", minimum=0.0)
    if (m is None) == (rho is None):
        d.error(None, "give either 'mass' (kg per dropper) or 'mass_per_length' (kg/m), not both")
    return DropperModel(stiffness=k, axial_stiffness=ea, mass=m, mass_per_length=rho,
                        damping=d.parameter("damping", "N*s/m", minimum=0.0),
                        clamp_mass_contact_wire=d.parameter("clamp_mass_contact_wire", "kg", minimum=0.0),
                        clamp_mass_messenger_wire=d.parameter("clamp_mass_messenger_wire", "kg", minimum=0.0))


def _read_droppers(r: Reader, file: str, kind: str, span_lengths: list[float]):
    """(dropper positions per span, dropper model or None)."""
    d = r.section("droppers", required=(kind == "simple"))
    if kind == "trolley" and d is not None:
        r.error("droppers", "a trolley line has no droppers; use type: simple")
    if d is None:
        return [()] * len(span_lengths), None
    dropper_positions = _read_dropper_positions(d, r, file, span_lengths)
    dm = _read_dropper_model(d)
    d.finish()
    where = "positions_per_span" if d.has("positions_per_span") else "positions"
    for i, (pos, length) in enumerate(zip(dropper_positions, span_lengths)):
        if list(pos) != sorted(pos) or len(set(pos)) != len(pos):
            d.error(where, f"span {i + 1}: dropper positions must be strictly increasing")
        for x in pos:
            if not 0.0 < x < length:
                d.error(where, f"span {i + 1}: dropper at {x:g} m lies outside its span (0, {length:g}) m")
    return dropper_positions, dm


def _read_presag(r: Reader, dropper_positions, span_lengths: list[float]) -> list[tuple[float, ...]]:
    presag = [tuple(0.0 for _ in pos) for pos in dropper_positions]
    p = r.section("presag", required=False)
    if p is None:
        return presag
    if p.has("at_droppers"):
        values = p.quantity_list("at_droppers", "m")
        if p.has("midspan"):
            p.error(None, "give either 'midspan' or 'at_droppers', not both")
        for i, pos in enumerate(dropper_positions):
            if len(values) != len(pos):
                p.error("at_droppers", f"span {i + 1} has {len(pos)} droppers, got {len(values)} pre-sag values")
                break
        else:
            presag = [tuple(values) for _ in dropper_positions]
    else:
        mid = p.parameter("midspan", "m", minimum=0.0)
        presag = [tuple(4.0 * mid * x * (L - x) / L ** 2 for x in pos)
                  for pos, L in zip(dropper_positions, span_lengths)]
    p.string("provenance", default="")
    p.string("source", default="")
    p.finish()
    return presag


def _read_mesh(r: Reader) -> tuple[float, float]:
    """(element length m, support grading m)."""
    mesh = r.section("mesh")
    if mesh is None:
        return 1.0, 0.125
    element_length = mesh.quantity("element_length", "m", positive=True)
    grading = mesh.quantity("support_grading", "m", default=element_length / 8, minimum=0.0)
    mesh.finish()
    return element_length, grading


def read_catenary(data: dict, file: str) -> CatenaryModel:
    """Validate a catenary mapping; raises :class:`ConfigError` listing every problem."""
    r = Reader(file, data)
    name = r.string("name", default=Path(file).stem)
    r.string("description", default="")
    kind = r.choice("type", CATENARY_TYPES)
    span_lengths = _read_spans(r)
    encumbrance = r.parameter("encumbrance", "m", positive=True) if kind == "simple" else \
        r.parameter("encumbrance", "m", default=0.0, minimum=0.0)
    stagger_raw = r.data.get("stagger")
    r.has("stagger")
    cw_height = r.parameter("contact_wire_height", "m", default=None, positive=True)
    if cw_height is None:  # where pantographs stand: only the multibody model needs it
        cw_height = 5.3
        r.provenance["contact_wire_height"] = Provenance("assumed", "pantocat default: nominal 5.3 m above rail")
    cw = _wire(r.section("contact_wire"))
    mw = _wire(r.section("messenger_wire", required=(kind == "simple")))
    if kind == "trolley" and mw is not None:
        r.error("messenger_wire", "a trolley line has no messenger wire; use type: simple")
    dropper_positions, dm = _read_droppers(r, file, kind, span_lengths)
    presag = _read_presag(r, dropper_positions, span_lengths)
    msup = _support(r.section("messenger_supports", required=(kind == "simple")))
    sarm = _support(r.section("steady_arms"))
    element_length, grading = _read_mesh(r)
    gravity = r.quantity("gravity", "m/s**2", default=9.81, minimum=0.0)
    lateral = read_stagger(r, stagger_raw, len(span_lengths) + 1, kind == "simple")
    r.finish()

    r.raise_if_problems()
    return CatenaryModel(
        name=name, file=file, type=kind, span_lengths=tuple(span_lengths),
        dropper_positions=tuple(tuple(p) for p in dropper_positions),
        presag_at_droppers=tuple(presag), encumbrance=encumbrance,
        stagger=max((abs(z) for z in lateral.contact_wire), default=0.0), lateral=lateral,
        contact_wire_height=cw_height,
        contact_wire=cw, messenger_wire=mw, droppers=dm, messenger_supports=msup, steady_arms=sarm,
        element_length=element_length, support_grading=grading, gravity=gravity, provenance=dict(r.provenance))


def _stagger_of(r: Reader, key: str, raw, n_supports: int) -> tuple[float, ...] | None:
    """One wire's stagger: ``{alternating: {value: '0.2 m', ...}}`` (+value at the first support, then
    -value, +value, ...) or ``{at_supports: ['0.2 m', '-0.2 m', ...], provenance: ..., source: ...}``
    (one value per support)."""
    if not isinstance(raw, dict):
        r.error(key, "expected {alternating: {value: '0.2 m', provenance: ..., source: ...}} or "
                     "{at_supports: ['0.2 m', '-0.2 m', ...], provenance: ..., source: ...}")
        return None
    w = Reader(r.file, raw, r.key_path(key), r.problems, r.provenance)
    if w.has("alternating") == w.has("at_supports"):
        w.error(None, "give either 'alternating' (one value, sign alternating from support to support) or "
                      f"'at_supports' (a list of {n_supports} values, one per support)")
        w.finish()
        return None
    if w.has("alternating"):
        v = w.parameter("alternating", "m", minimum=0.0)
        w.finish()
        return tuple(v if i % 2 == 0 else -v for i in range(n_supports))
    values = w.quantity_list("at_supports", "m")
    label = w.choice("provenance", PROVENANCE_LABELS)
    r.provenance[w.key_path("at_supports")] = Provenance(label, w.string("source", default=""))
    w.finish()
    if len(values) != n_supports:
        w.error("at_supports", f"expected one value per support: {n_supports} values for "
                               f"{n_supports - 1} spans, got {len(values)}")
        return None
    return tuple(values)


def read_stagger(r: Reader, raw, n_supports: int, has_messenger: bool) -> LateralLayout:
    """The ``stagger`` key (3D only). Old form ``stagger: {value: '0.2 m', ...}``: the contact wire
    alternates +-value; new form ``stagger: {contact_wire: ..., messenger_wire: ...}`` (see
    :func:`_stagger_of`; the messenger follows the contact wire unless given)."""
    zero = tuple(0.0 for _ in range(n_supports))
    if raw is None:
        return LateralLayout(zero, zero if has_messenger else None, False)
    if isinstance(raw, dict) and "value" in raw:  # one value: alternating, both wires
        v = r.parameter("stagger", "m", minimum=0.0)
        cw = tuple(v if i % 2 == 0 else -v for i in range(n_supports))
        return LateralLayout(cw, cw if has_messenger else None, True)
    s = r.section("stagger")
    if s is None:
        return LateralLayout(zero, zero if has_messenger else None, False)
    cw = _stagger_of(s, "contact_wire", s.data.get("contact_wire"), n_supports) if s.has("contact_wire") else None
    if not s.has("contact_wire"):
        s.error("contact_wire", "missing required key")
    mw = cw
    if s.has("messenger_wire"):
        if not has_messenger:
            s.error("messenger_wire", "a trolley line has no messenger wire")
        mw = _stagger_of(s, "messenger_wire", s.data.get("messenger_wire"), n_supports)
    s.finish()
    cw = cw or zero
    return LateralLayout(cw, (mw or cw) if has_messenger else None, True)


def load_catenary(path: str | Path) -> CatenaryModel:
    """Load and validate a catenary model file."""
    return read_catenary(load_yaml_file(path), str(path))
