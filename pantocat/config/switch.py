"""A railway switch (``type: switch`` catenary files) and the switch study (``study: switch``).

At a switch the contact wire of the turnout track comes in from the side of the pantograph. The
file gives the main contact wire (a straight rigid wire holding the bow at a static force, at a
lateral position over the bow; or the contact wire of a full catenary, ``model: catenary``, which
the turnout wire crosses at ``crossing_at`` along that line) and the turnout wire: a pre-tensioned 3D ANCF cable of its own
between two fixed anchors, a straight chord in plan and elevation through the crossing point.

Geometry (the model's frame: x along the track, y up, z lateral + right, from the bow's centre line
and the main wire's height): in plan the turnout wire crosses the main wire at x_c with the
horizontal incidence beta to the track, coming from ``side`` (right: from +z); in elevation it
rises towards the crossing at the vertical incidence gamma (it comes in below the main wire's level:
the case a horn must lift it) and passes the crossing ``landing_height`` above the main wire. So
before the crossing z(x) = z_main + s (x_c - x) tan(beta), y(x) = h_land - (x_c - x) tan(gamma)
/ cos(beta) (s = +1 right, -1 left).
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import ConfigError, Problem
from .catenary import CatenaryModel, WireModel, load_catenary, read_wire
from .fields import Provenance, Reader, load_yaml_file
from .pantograph import load_pantograph
from .three_d import TubeContactLaw, read_tube_law

SIDES = {"right": 1.0, "left": -1.0}


@dataclass(frozen=True)
class MainWire:
    """The main contact wire as a straight rigid wire along the track."""

    lateral_position: float  # m, from the bow's centre line (+ right)
    static_force: float      # N, with which it holds the bow down


@dataclass(frozen=True)
class MainCatenary:
    """The main contact wire as the contact wire of a full catenary (a crossed switch: the turnout
    wire crosses it, and a pantograph on the main line lifts both there)."""

    model: CatenaryModel
    crossing_at: float       # m, x of the crossing along the main line


@dataclass(frozen=True)
class SwitchLine:
    """A switch: the rigid main wire and the turnout wire, its anchors and incidence."""

    name: str
    file: str
    line_length: float             # m, along the track, anchor to anchor of the turnout wire
    crossing: float                # m, x of the crossing in plan (0 < x_c < line_length)
    horizontal_incidence: float    # rad, in plan, to the track
    vertical_incidence: float      # rad, in elevation, rising towards the crossing
    landing_height: float          # m, turnout wire above the main wire at the crossing
    side: float                    # +1: the turnout wire comes from the right (+z), -1: left
    main_wire: MainWire | MainCatenary
    turnout_wire: WireModel
    wire_radius: float             # m, of the turnout wire's section (contact geometry)
    element_length: float          # m, of the turnout wire's ANCF elements
    provenance: dict[str, Provenance] = field(default_factory=dict, compare=False, repr=False)

    @property
    def on_catenary(self) -> bool:
        return isinstance(self.main_wire, MainCatenary)

    @property
    def crossing_x(self) -> float:
        """x of the crossing in the run's frame: along the main line on a catenary, else the turnout's."""
        return self.main_wire.crossing_at if self.on_catenary else self.crossing

    def turnout_at(self, x: float) -> tuple[float, float]:
        """(height above the main wire, lateral position) of the turnout wire's chord at x (m, from
        its first anchor); on a catenary the lateral position from the main wire's at the crossing."""
        d = self.crossing - x
        main = 0.0 if self.on_catenary else self.main_wire.lateral_position
        return (self.landing_height - d * math.tan(self.vertical_incidence) / math.cos(self.horizontal_incidence),
                main + self.side * d * math.tan(self.horizontal_incidence))

    def mirrored(self) -> "SwitchLine":
        """The same switch seen from the other side of the track (a catenary's stagger stays)."""
        main = self.main_wire if self.on_catenary else MainWire(-self.main_wire.lateral_position,
                                                                self.main_wire.static_force)
        return dataclasses.replace(self, side=-self.side, main_wire=main)


def _angle(r: Reader, key: str) -> float:
    """An incidence angle strictly between 0 and 90 degrees (rad)."""
    value = r.quantity(key, "rad")
    if value == value and not 0.0 < value < math.pi / 2:
        r.error(key, f"{math.degrees(value):g} deg: an incidence angle lies strictly between 0 and 90 deg (0: the "
                     "wires never meet; 90: the turnout wire crosses the track square)")
    return value


def _main_catenary(m: Reader, base: Path) -> MainCatenary | None:
    """``model: catenary``: the catenary file (relative to the switch file) and where the turnout
    wire crosses its contact wire."""
    model, name = None, m.string("catenary")
    try:
        model = load_catenary(base / name) if name else None
    except ConfigError as exc:
        m.problems.extend(exc.problems)
    x_c = m.quantity("crossing_at", "m")
    if model is not None and x_c == x_c and not 0.0 < x_c < model.length:
        m.error("crossing_at", f"{x_c:g} m: the crossing lies outside the main line (0 to {model.length:g} m)")
    return MainCatenary(model, x_c) if model is not None else None


def _main_wire(r: Reader, base: Path) -> MainWire | MainCatenary | None:
    m = r.section("main_wire")
    if m is None:
        return None
    if m.choice("model", ("rigid", "catenary")) == "catenary":
        main = _main_catenary(m, base)
    else:
        main = MainWire(m.parameter("lateral_position", "m"), m.parameter("static_force", "N", positive=True))
    m.finish()
    return main


def read_switch_line(data: dict, file: str) -> SwitchLine:
    """Validate a ``type: switch`` catenary mapping; raises ``ConfigError`` listing every problem."""
    r = Reader(file, data)
    name = r.string("name", default=Path(file).stem)
    r.string("description", default="")
    r.choice("type", ("switch",))
    length = r.quantity("line_length", "m", positive=True)
    main = _main_wire(r, Path(file).parent)
    c = r.section("crossing")
    x_c = beta = gamma = h = float("nan")
    side = 1.0
    if c is not None:
        x_c = c.quantity("position", "m")
        if x_c == x_c and length == length and not 0.0 < x_c < length:
            c.error("position", f"{x_c:g} m: the crossing lies outside the line (0 to {length:g} m)")
        beta, gamma = _angle(c, "horizontal_incidence"), _angle(c, "vertical_incidence")
        h = c.parameter("landing_height", "m")
        side = SIDES[c.choice("side", tuple(SIDES), default="right")]
        c.finish()
    t = r.section("turnout_wire")
    wire_radius = element = float("nan")
    wire = None
    if t is not None:
        wire_radius = t.parameter("radius", "m", positive=True)
        element = t.quantity("element_length", "m", default=1.0, positive=True)
        wire = read_wire(t)
    r.finish()
    r.raise_if_problems()
    return SwitchLine(name, file, length, x_c, beta, gamma, h, side, main, wire, wire_radius, element,
                      dict(r.provenance))


def load_switch_line(path: str | Path) -> SwitchLine:
    """Load and validate a switch catenary file."""
    return read_switch_line(dict(load_yaml_file(path)), str(path))


@dataclass(frozen=True)
class SwitchStudy:
    """``study: switch``: one pantograph under the switch at one speed."""

    name: str
    file: str
    line: SwitchLine
    pantograph: object             # PantographModel (3D head: strips with length, horns as tubes)
    speed: float                   # m/s
    start: float                   # m, x of the bow's centre at t = 0
    end: float                     # m, x of the bow's centre at the end of the run
    strip_end_radius: float        # m, rounded ends of the strips (capsules)
    strip_contact: TubeContactLaw
    time_step: float               # s


def _check_horns(r: Reader, pantograph, strip_law: TubeContactLaw | None) -> None:
    """A switch needs the horns as tubes with their own law, stiffer than the strips'."""
    horns = pantograph.horn_profile
    where = f"pantograph {Path(pantograph.file).name}"
    if horns is None:
        r.error("pantograph", f"{where} has no horns: a switch study needs horns modelled as tubes")
        return
    radius_key, law_key = getattr(pantograph, "horn_tube_keys", ("horns.tube_radius", "horns.contact"))
    if horns.tube_radius is None:
        r.problems.append(Problem(pantograph.file, radius_key,
                                  "a switch study models the horn as a tube: give its radius, e.g. "
                                  f"{radius_key.rsplit('.', 1)[1]}: {{value: 12 mm, provenance: assumed, source: '...'}}"))
    if horns.contact is None:
        r.problems.append(Problem(pantograph.file, law_key,
                                  "a switch study needs the wire-on-horn penalty law: contact: {stiffness: ...}"))
    elif strip_law is not None and horns.contact.stiffness <= strip_law.stiffness:
        r.problems.append(Problem(pantograph.file, f"{law_key}.stiffness",
                                  f"{horns.contact.stiffness:g} N/m: the horn's penalty must be stiffer than the "
                                  f"strip's ({strip_law.stiffness:g} N/m in {Path(r.file).name}): a wire must not "
                                  "sink into the tube"))


def read_switch_study(data: dict, file: str) -> SwitchStudy:
    """Validate a switch study mapping (paths relative to the file)."""
    r = Reader(file, data)
    name = r.string("name", default=Path(file).stem)
    r.choice("study", ("switch",))
    base = Path(file).parent
    line = pantograph = None
    try:
        line = load_switch_line(base / r.string("catenary"))
    except ConfigError as exc:
        r.problems.extend(exc.problems)
    try:   # apart: a broken switch file does not hide the pantograph's problems
        pantograph = load_pantograph(base / r.string("pantograph"))
    except ConfigError as exc:
        r.problems.extend(exc.problems)
    speed = r.quantity("speed", "m/s", positive=True)
    start = r.quantity("start", "m", default=0.0)
    end = r.quantity("end", "m", default=float("nan"))
    s = r.section("strip_contact")
    law, radius = None, float("nan")
    if s is not None:
        law, radius = read_tube_law(s), s.parameter("end_radius", "m", positive=True)
        s.finish()
    time_step = r.quantity("time_step", "s", default=5e-4, positive=True)
    r.finish()
    if pantograph is not None:
        _check_horns(r, pantograph, law)
        if line is not None and line.on_catenary and pantograph.type != "lumped":
            r.error("pantograph", f"{Path(pantograph.file).name} is a {pantograph.type} pantograph: a crossing on a "
                                  "full catenary runs the lumped 3D pantograph")
    r.raise_if_problems()
    if end != end:
        end = line.crossing_x + 2.0
    return SwitchStudy(name, file, line, pantograph, speed, start, end, radius, law, time_step)


def load_switch_study(path: str | Path) -> SwitchStudy:
    """Load and validate a switch study file."""
    return read_switch_study(dict(load_yaml_file(path)), str(path))


# the axes a map may vary: the switch's (SwitchLine fields) and the pass's (SwitchStudy fields)
MAP_AXES = {"horizontal_incidence": "rad", "vertical_incidence": "rad", "landing_height": "m", "element_length": "m"}
MAP_STUDY_AXES = {"time_step": "s"}


@dataclass(frozen=True)
class SwitchMap:
    """``study: switch-map``: one switch study over a grid of incidence angles and landing heights,
    for several pantographs and head-suspension preloads (every combination)."""

    name: str
    file: str
    base: SwitchStudy
    pantographs: tuple[tuple[str, object], ...]        # (label, PantographModel)
    axes: tuple[tuple[str, tuple[float, ...]], ...]    # (switch line field, SI values)
    preloads: tuple[float | None, ...]                 # N per strip's spring box; None: the static share


def _map_axes(r: Reader) -> list[tuple[str, tuple[float, ...]]]:
    g = r.section("grid")
    axes = []
    if g is None:
        return axes
    for key, unit in {**MAP_AXES, **MAP_STUDY_AXES}.items():
        values = g.quantity_list(key, unit, positive=key != "landing_height") if g.has(key) else []
        if unit == "rad" and any(v >= math.pi / 2 for v in values):   # 0 and below: refused as not positive
            g.error(key, "an incidence angle lies strictly between 0 and 90 deg")
        if values:
            axes.append((key, tuple(values)))
    if not axes:
        g.error(None, f"give at least one of {', '.join([*MAP_AXES, *MAP_STUDY_AXES])}")
    g.finish()
    return axes


def read_switch_map(data: dict, file: str) -> SwitchMap:
    """Validate a switch map mapping (paths relative to the file)."""
    r = Reader(file, data)
    name = r.string("name", default=Path(file).stem)
    r.string("description", default="")
    r.choice("study", ("switch-map",))
    base_dir = Path(file).parent
    study, pantographs = None, []
    try:
        study = load_switch_study(base_dir / r.string("switch"))
    except ConfigError as exc:
        r.problems.extend(exc.problems)
    p = r.section("pantographs", required=False)
    if p is not None:
        for label in list(p.data):
            try:
                pantographs.append((str(label), load_pantograph(base_dir / p.string(str(label)))))
            except ConfigError as exc:
                r.problems.extend(exc.problems)
        p.finish()
    axes = _map_axes(r)
    preloads = tuple(r.quantity_list("preloads", "N", positive=True)) if r.has("preloads") else ()
    r.finish()
    if study is not None:
        for _, pan in pantographs:
            _check_horns(r, pan, study.strip_contact)
        if study.line.on_catenary:
            r.error("switch", "a map runs its passes on a rigid main wire (main_wire: {model: rigid}); a crossing "
                              "on a full catenary is one study: pantocat switch")
    r.raise_if_problems()
    if not pantographs:
        pantographs = [("study", study.pantograph)]
    return SwitchMap(name, file, study, tuple(pantographs), tuple(axes), preloads or (None,))


def load_switch_map(path: str | Path) -> SwitchMap:
    """Load and validate a switch map file."""
    return read_switch_map(dict(load_yaml_file(path)), str(path))
