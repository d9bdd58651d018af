"""Simulation files (``studies/*.yaml``): which catenary, which pantographs where, how fast, how
long, which solver, what to analyse. The Python API mirrors it: :class:`SimulationConfig`."""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

from .catenary import CatenaryModel, load_catenary
from .fields import Provenance, Reader, load_yaml_file
from .pantograph import load_pantograph
from .registry import resolve
from ..errors import ConfigError, Problem

INTEGRATORS = ("generalized_alpha", "newmark")
MODES = ("monolithic", "cosim", "linear")
INTERPOLATIONS = ("linear", "hermite")
WIRE_MODELS = ("ancf", "tensioned_beam")


@dataclass(frozen=True)
class PantographPlacement:
    name: str
    model: object          # LumpedPantograph or MultibodyPantograph
    start: float           # m along the line at t = 0


@dataclass(frozen=True)
class ContactLaw:
    """Penalty contact F = k g^e + c dg/dt for g > 0, else 0; friction mu F along the wire."""

    stiffness: float = 50e3   # N/m^e
    exponent: float = 1.0
    damping: float = 0.0      # N s/m
    friction: float = 0.0


@dataclass(frozen=True)
class SolverSettings:
    mode: str = "monolithic"
    time_step: float = 1e-3           # s (FE step in co-simulation)
    integrator: str = "generalized_alpha"
    spectral_radius: float = 0.5      # rho_inf of generalized-alpha: damps stiff axial modes
    element_length: float | None = None  # m, overrides the catenary file
    newton_tolerance: float = 1e-5  # sigma moves 0.02 % from 1e-6 (accuracy study)
    modified_newton: bool = True
    # wires in dynamics: non-linear ANCF cables, or tensioned beams linearised about the static
    # state (catenary/linearised.py: ~3x faster, sigma within 1 %); statics always uses ANCF
    wire_model: str = "ancf"
    # co-simulation: multibody side
    mb_max_step: float | None = None  # s, largest RK step on the MB side (default h_FE / 4)
    mb_tolerance: float = 1e-6
    interpolation: str = "hermite"


@dataclass(frozen=True)
class AnalysisSettings:
    section: tuple[float, float] | None = None   # m along the line; None: central spans
    filter_hz: float = 20.0


@dataclass(frozen=True)
class OutputSettings:
    solution_file: bool = True
    write_period: float = 0.01   # s, for the viewer's solution file


@dataclass(frozen=True)
class SimulationConfig:
    name: str
    file: str
    catenary: CatenaryModel
    pantographs: tuple[PantographPlacement, ...]
    speed: float                      # m/s
    distance: float | None            # m travelled; None: until the section is passed
    contact: ContactLaw = ContactLaw()
    solver: SolverSettings = SolverSettings()
    analysis: AnalysisSettings = AnalysisSettings()
    output: OutputSettings = OutputSettings()
    provenance: dict[str, Provenance] = field(default_factory=dict, compare=False, repr=False)

    def with_changes(self, **kw) -> "SimulationConfig":
        return replace(self, **kw)

    def section(self) -> tuple[float, float]:
        """Analysis section in m: the two central spans unless the file says otherwise."""
        if self.analysis.section is not None:
            return self.analysis.section
        xs = self.catenary.support_x
        n = len(xs) - 1
        if n <= 2:
            return xs[0], xs[-1]
        mid = n // 2
        return (xs[mid - 1], xs[mid + 1]) if n % 2 == 0 else (xs[mid], xs[mid + 1])

    def travel(self) -> float:
        """Distance travelled (m): given, or until the last pantograph has left the section."""
        if self.distance is not None:
            return self.distance
        last = min(p.start for p in self.pantographs)
        return self.section()[1] + 10.0 - last  # margin: the last support's uplift peaks after passage

    @property
    def duration(self) -> float:
        return self.travel() / self.speed


def fast_solver(settings: SolverSettings) -> SolverSettings:
    """The same settings for the fast solver (solver/linear.py), which integrates tensioned-beam wires."""
    return replace(settings, mode="linear", wire_model="tensioned_beam")


def linear_mode_problems(pantographs, contact: ContactLaw) -> list[str]:
    """Why the fast solver cannot run these pantographs and this contact (it integrates the vertical
    coordinates of lumped chains); empty when it can."""
    out = [f"mode 'linear' takes lumped pantographs only; pantograph '{pl.name}' is '{pl.model.type}' "
           "(use mode 'monolithic' or 'cosim')" for pl in pantographs if pl.model is not None and pl.model.type != "lumped"]
    out += [f"mode 'linear' integrates its own lumped chain without head suspensions; pantograph '{pl.name}' has a "
            f"{pl.model.head_suspension.type} head suspension (use mode 'monolithic')" for pl in pantographs
            if pl.model is not None and pl.model.type == "lumped" and getattr(pl.model, "head_suspension", None)]
    if contact.friction:
        out.append("mode 'linear' has no along-track motion, so no contact friction; set contact.friction to 0 "
                   "or use mode 'monolithic'")
    return out


def read_simulation(data: dict, file: str) -> SimulationConfig:
    r = Reader(file, data)
    name = r.string("name", default=Path(file).stem)
    r.string("description", default="")
    problems_before = len(r.problems)
    catenary = None
    cat_name = r.string("catenary")
    if cat_name:
        try:
            catenary = load_catenary(resolve(cat_name, "catenary", file, file, "catenary"))
        except ConfigError as exc:
            r.problems.extend(exc.problems)
    speed = r.quantity("speed", "m/s", positive=True)

    placements = []
    for p in r.sections("pantographs"):
        pname = p.string("name", default=f"pantograph {len(placements) + 1}")
        model_name = p.string("model")
        start = p.quantity("start", "m", minimum=0.0)
        p.finish()
        model = None
        if model_name:
            try:
                model = load_pantograph(resolve(model_name, "pantograph", file, file, p.key_path("model")))
            except ConfigError as exc:
                r.problems.extend(exc.problems)
        if catenary is not None and start == start and not 0.0 <= start < catenary.length:
            p.error("start", f"{start:g} m is outside the line (0 to {catenary.length:g} m)")
        placements.append(PantographPlacement(pname, model, start))
    names = [pl.name for pl in placements]
    if len(set(names)) != len(names):
        r.error("pantographs", f"pantograph names must be unique, got {names}")

    distance = None
    if r.has("distance") and r.has("duration"):
        r.error("duration", "give either 'distance' or 'duration', not both")
    if r.has("distance"):
        distance = r.quantity("distance", "m", positive=True)
    elif r.has("duration"):
        distance = r.quantity("duration", "s", positive=True) * speed

    c = r.section("contact", required=False)
    contact = ContactLaw()
    if c is not None:
        contact = ContactLaw(stiffness=c.parameter("stiffness", "N/m", default=50e3, positive=True),
                             exponent=c.number("exponent", default=1.0, minimum=1.0, maximum=2.0),
                             damping=c.parameter("damping", "N*s/m", default=0.0, minimum=0.0),
                             friction=c.number("friction", default=0.0, minimum=0.0, maximum=1.0))
        c.finish()

    s = r.section("solver", required=False)
    solver = SolverSettings()
    if s is not None:
        solver = SolverSettings(
            mode=s.choice("mode", MODES, default="monolithic"),
            time_step=s.quantity("time_step", "s", default=1e-3, positive=True, maximum=0.05),
            integrator=s.choice("integrator", INTEGRATORS, default="generalized_alpha"),
            spectral_radius=s.number("spectral_radius", default=0.5, minimum=0.0, maximum=1.0),
            element_length=s.quantity("element_length", "m", default=None, positive=True),
            newton_tolerance=s.number("newton_tolerance", default=1e-5, positive=True),
            modified_newton=s.flag("modified_newton", default=True),
            wire_model=s.choice("wire_model", WIRE_MODELS, default="ancf"),
            mb_max_step=s.quantity("mb_max_step", "s", default=None, positive=True),
            mb_tolerance=s.number("mb_tolerance", default=1e-6, positive=True),
            interpolation=s.choice("interpolation", INTERPOLATIONS, default="hermite"))
        if solver.mode == "linear":
            if s.has("wire_model") and solver.wire_model != "tensioned_beam":
                s.error("wire_model", "mode 'linear' integrates the tensioned-beam wires; use mode 'monolithic' "
                                      f"for '{solver.wire_model}'")
            solver = fast_solver(solver)
            for message in linear_mode_problems(placements, contact):
                s.error("mode", message)
        s.finish()

    a = r.section("analysis", required=False)
    analysis = AnalysisSettings()
    if a is not None:
        section = None
        if a.has("section"):
            sec = a.quantity_list("section", "m", minimum=0.0, length=2)
            if len(sec) == 2 and sec[0] == sec[0] and sec[1] == sec[1]:
                if not sec[0] < sec[1]:
                    a.error("section", f"start must be before end, got {sec[0]:g} m to {sec[1]:g} m")
                elif catenary is not None and sec[1] > catenary.length:
                    a.error("section", f"ends at {sec[1]:g} m, beyond the line ({catenary.length:g} m)")
                section = (sec[0], sec[1])
        analysis = AnalysisSettings(section=section,
                                    filter_hz=a.quantity("filter", "Hz", default=20.0, positive=True))
        a.finish()

    o = r.section("outputs", required=False)
    output = OutputSettings()
    if o is not None:
        output = OutputSettings(solution_file=o.flag("solution_file", default=True),
                                write_period=o.quantity("write_period", "s", default=0.01, positive=True))
        o.finish()
    r.finish()

    if catenary is not None and speed == speed and len(r.problems) == problems_before:
        c_wave = catenary.contact_wire.wave_speed
        if speed >= c_wave:
            r.error("speed", f"{speed * 3.6:.0f} km/h is at or above the contact wire's wave speed "
                             f"sqrt(T/rho) = {c_wave * 3.6:.0f} km/h: no steady contact is possible")
        if distance is not None:
            for pl in placements:
                if pl.start + distance > catenary.length:
                    r.error("distance", f"pantograph '{pl.name}' would run off the line: start {pl.start:g} m "
                                        f"+ {distance:g} m > {catenary.length:g} m")
    r.raise_if_problems()
    cfg = SimulationConfig(name=name, file=file, catenary=catenary, pantographs=tuple(placements), speed=speed,
                           distance=distance, contact=contact, solver=solver, analysis=analysis, output=output,
                           provenance=dict(r.provenance))
    for pl in placements:
        if pl.start + cfg.travel() > catenary.length:
            raise ConfigError([Problem(file, "pantographs", f"pantograph '{pl.name}' starting at {pl.start:g} m "
                                       "would run off the line before the analysis section ends; give "
                                       "'distance' or start it earlier")])
    return cfg


def load_simulation(path: str | Path) -> SimulationConfig:
    """Load and validate a simulation file (catenary and pantograph files are resolved relative
    to it, or by the name of a shipped model)."""
    return read_simulation(dict(load_yaml_file(path)), str(path))
