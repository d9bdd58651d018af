"""Catenary model files (``models/catenaries/*.yaml``) → :class:`CatenaryModel` in SI units."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .fields import PROVENANCE_LABELS, Provenance, Reader, load_yaml_file
from .plausibility import check_stagger, check_system_height

CATENARY_TYPES = ("simple", "trolley")
DEFECT_TYPES = ("dropper_length", "dropper_missing", "point_mass", "wear", "steady_arm", "stagger_error",
                "height_step")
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
class Defect:
    """One defect of a real line (``catenary/defects.py`` applies it to the form-found design).
    Indices are 1-based as in the files: ``span``, ``dropper`` (within its span), ``support``."""

    type: str                      # one of DEFECT_TYPES
    position: float = 0.0          # m along the line (point_mass, height_step; wear: range start)
    end: float = 0.0               # m, wear: range end
    span: int = 0                  # dropper_length, dropper_missing
    dropper: int = 0
    support: int = 0               # steady_arm, stagger_error
    error: float = 0.0             # m: dropper length error (+ longer), arm height error (+ higher),
    #                                stagger error (+ towards +z)
    mass: float = 0.0              # kg, point_mass
    bending_stiffness: float = 0.0  # N m^2, point_mass: added over ``length`` centred on the mass
    length: float = 0.0            # m
    remaining_section: float = 1.0  # wear: worn / nominal cross-section
    stiffness: float | None = None  # N/m, steady_arm: its vertical stiffness (None: the line's)
    angle: float = 0.0             # rad, height_step: the kink (+: the wire turns upwards)


@dataclass(frozen=True)
class MeasuredProfile:
    """A recording car's contact-wire profile: the form-finding fits the dropper lengths to it."""

    file: str
    position: tuple[float, ...]   # m along the line
    height: tuple[float, ...]     # m above the rail
    stagger: tuple[float, ...]    # m, + towards +z

    def height_at(self, x) -> np.ndarray:
        return np.interp(x, self.position, self.height)


@dataclass(frozen=True)
class FineZone:
    """Where the mesh keeps the file's element length (m along the line, the part the pantographs
    run over plus a margin); elsewhere it coarsens to ``coarse_length`` (m), doubling per gap
    between break points. Set for a run (``SimulationConfig.meshed_catenary``), not by the file."""

    start: float
    end: float
    coarse_length: float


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
    defects: tuple[Defect, ...] = ()             # the real line's deviations from the design
    measured: MeasuredProfile | None = None      # the CW as measured: the form-finding's target
    fine_zone: FineZone | None = None            # a graded mesh (None: element_length everywhere)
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
        for x in pos if length > 0 else ():  # a span of no length is reported once, under spans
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
    defects = read_defects(r, span_lengths, dropper_positions)
    measured = read_measured_profile(r, sum(span_lengths))
    if measured is not None:
        if r.has("presag"):
            r.error("presag", "give either 'presag' or 'measured_profile' (the measured heights are the target)")
        zs = tuple(float(z) for z in np.interp(np.cumsum([0.0, *span_lengths]), measured.position, measured.stagger))
        lateral = LateralLayout(zs, (lateral.messenger_wire or zs) if kind == "simple" else None, True)
    check_stagger(r, stagger_raw, lateral)
    check_system_height(r, span_lengths, encumbrance, cw, mw, dropper_positions, presag)
    r.finish()

    r.raise_if_problems()
    return CatenaryModel(
        name=name, file=file, type=kind, span_lengths=tuple(span_lengths),
        dropper_positions=tuple(tuple(p) for p in dropper_positions),
        presag_at_droppers=tuple(presag), encumbrance=encumbrance,
        stagger=max((abs(z) for z in lateral.contact_wire), default=0.0), lateral=lateral,
        contact_wire_height=cw_height,
        contact_wire=cw, messenger_wire=mw, droppers=dm, messenger_supports=msup, steady_arms=sarm,
        element_length=element_length, support_grading=grading, gravity=gravity, defects=defects, measured=measured,
        provenance=dict(r.provenance))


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


def _on_line(d: Reader, key: str, length: float) -> float:
    x = d.quantity(key, "m")
    if np.isfinite(x) and not 0.0 < x < length:
        d.error(key, f"{x:g} m lies outside the line (0, {length:g}) m")
    return x


def _dropper_index(d: Reader, dropper_positions) -> tuple[int, int]:
    span = d.integer("span", minimum=1)
    dropper = d.integer("dropper", minimum=1)
    if 1 <= span <= len(dropper_positions):
        n = len(dropper_positions[span - 1])
        if dropper > n:
            d.error("dropper", f"span {span} has {n} droppers (numbered from 1), got {dropper}")
    elif span >= 1:
        d.error("span", f"the line has {len(dropper_positions)} spans (numbered from 1), got {span}")
    return span, dropper


def _support_index(d: Reader, n_supports: int) -> int:
    support = d.integer("support", minimum=1)
    if support > n_supports:
        d.error("support", f"the line has {n_supports} supports (numbered from 1), got {support}")
    return support


def _read_defect(d: Reader, kind: str, length: float, dropper_positions) -> Defect:
    """One entry of ``defects``: its keys depend on its type (docs/defects.md)."""
    if kind in ("dropper_length", "dropper_missing"):
        if not any(dropper_positions):
            d.error("type", "the line has no droppers")
        span, dropper = _dropper_index(d, dropper_positions)
        error = d.parameter("error", "m") if kind == "dropper_length" else 0.0
        return Defect(kind, span=span, dropper=dropper, error=error)
    if kind in ("steady_arm", "stagger_error"):
        support = _support_index(d, len(dropper_positions) + 1)
        error = d.parameter("error", "m", default=0.0) if kind == "steady_arm" else d.parameter("error", "m")
        stiffness = d.parameter("stiffness", "N/m", default=None, positive=True) if kind == "steady_arm" else None
        return Defect(kind, support=support, error=error, stiffness=stiffness)
    if kind == "wear":
        start, end = _on_line(d, "start", length), _on_line(d, "end", length)
        if np.isfinite(start) and np.isfinite(end) and not end > start:
            d.error("end", f"must lie after start ({start:g} m), got {end:g} m")
        ratio = d.parameter("remaining_section", "1", positive=True, maximum=1.0)
        return Defect(kind, position=start, end=end, remaining_section=ratio)
    x = _on_line(d, "position", length)
    if kind == "height_step":
        return Defect(kind, position=x, angle=d.parameter("angle", "rad"))
    mass = d.parameter("mass", "kg", positive=True)
    ei = d.parameter("bending_stiffness", "N*m**2", default=0.0, minimum=0.0)
    span = d.quantity("length", "m", default=0.0, minimum=0.0)
    if ei > 0 and not span > 0:
        d.error("length", "an added bending stiffness needs the length it acts over (> 0 m)")
    return Defect(kind, position=x, mass=mass, bending_stiffness=ei, length=span)


def read_defects(r: Reader, span_lengths: list[float], dropper_positions) -> tuple[Defect, ...]:
    """The optional ``defects`` list: deviations of the real line from its design, each with provenance."""
    if not r.has("defects") or r.data.get("defects") is None:
        return ()
    if not isinstance(r.data["defects"], list):
        r.error("defects", "expected a list of defects, e.g. [{type: point_mass, position: '313.75 m', "
                           "mass: {value: '5 kg', provenance: assumed, source: '...'}}]")
        return ()
    out = []
    for d in r.sections("defects"):
        kind = d.choice("type", DEFECT_TYPES)
        d.string("description", default="")
        out.append(_read_defect(d, kind, sum(span_lengths), dropper_positions))
        d.finish()
    return tuple(out)


PROFILE_COLUMNS = ("position", "height", "stagger")


def _profile_rows(r: Reader, path: Path) -> list[tuple[float, float, float]] | None:
    """The CSV's rows (metres), or None after a problem named with its CSV line."""
    import csv

    where = f"{path.name}: CSV line"
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    header = [h.strip() for h in rows[0]] if rows else []
    missing = [c for c in PROFILE_COLUMNS if c not in header]
    if missing:
        r.error("file", f"{where} 1: missing column(s) {', '.join(missing)}; expected a header "
                        f"{','.join(PROFILE_COLUMNS)} (metres)")
        return None
    cols = [header.index(c) for c in PROFILE_COLUMNS]
    out = []
    for n, row in enumerate(rows[1:], start=2):
        try:
            out.append(tuple(float(row[c]) for c in cols))
        except (ValueError, IndexError):
            r.error("file", f"{where} {n}: expected three numbers (position, height, stagger in m), got {row}")
            return None
        if len(out) > 1 and not out[-1][0] > out[-2][0]:
            r.error("file", f"{where} {n}: positions must increase, {out[-1][0]:g} m after {out[-2][0]:g} m")
            return None
    return out


def read_measured_profile(r: Reader, length: float) -> MeasuredProfile | None:
    """``measured_profile: {file: profile.csv, provenance: ..., source: ...}`` (relative to the
    catenary file): the contact wire as a recording car measured it, position, height above the
    rail, stagger, covering the whole line."""
    m = r.section("measured_profile", required=False)
    if m is None:
        return None
    name = m.string("file")
    label = m.choice("provenance", PROVENANCE_LABELS)
    r.provenance[m.key_path("file")] = Provenance(label, m.string("source", default=""))
    m.finish()
    path = Path(name) if Path(name).is_absolute() else Path(r.file).parent / name
    if not path.is_file():
        m.error("file", f"measured profile '{name}' not found (looked at {path})")
        return None
    rows = _profile_rows(m, path)
    if rows is not None and len(rows) < 2:
        m.error("file", f"{path.name}: needs at least two rows")
    if rows is None or len(rows) < 2:
        return None
    pos, height, stagger = (tuple(c) for c in zip(*rows))
    if pos[0] > 0.0 or pos[-1] < length:
        m.error("file", f"{path.name}: covers {pos[0]:g} to {pos[-1]:g} m, the line 0 to {length:g} m")
    return MeasuredProfile(str(path), pos, height, stagger)


def load_catenary(path: str | Path) -> CatenaryModel:
    """Load and validate a catenary model file."""
    return read_catenary(load_yaml_file(path), str(path))
