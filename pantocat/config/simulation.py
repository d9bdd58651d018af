"""Simulation files (``studies/*.yaml``): which catenary, which pantographs where, how fast, how
long, which solver, what to analyse. The Python API mirrors it: :class:`SimulationConfig`."""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from .catenary import CatenaryModel, FineZone, load_catenary
from .fields import Provenance, Reader, load_yaml_file
from .multibody import NEEDS_3D
from .pantograph import PantographModel, load_pantograph
from .realtime import RealtimeSettings, read_realtime
from .registry import resolve
from .solvers import ALIASES, SOLVERS, WIRE_MODELS
from .three_d import LateralInput, check_dimensions, read_dimensions, read_lateral_input
from ..errors import ConfigError, Problem

INTEGRATORS = ("generalized_alpha", "newmark")
MODES = tuple(SOLVERS)
INTERPOLATIONS = ("linear", "hermite")


@dataclass(frozen=True)
class PantographPlacement:
    name: str
    model: PantographModel  # any registered kind (lumped, multibody)
    start: float           # m along the line at t = 0
    lateral: LateralInput = LateralInput()  # 3D only: offset and sway of the centre line
    mean_force: float | None = None  # N: hold the run's mean contact force here (studies/trim.py)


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
    # relative; None: the solver's own (``relative_tolerance``), so it follows a change of mode
    newton_tolerance: float | None = None
    modified_newton: bool = True
    # the ANCF cables of the dynamics with Exudyn's reduced-order Gauss rule (sigma 7e-7 relative)
    reduced_integration: bool = True
    # Exudyn's threads for the residual (parallel.numberOfThreads); 1 unless a file asks
    threads: int = 1
    # a graded mesh: the element length of the file (or element_length) where the strips run plus
    # fine_margin, coarsening to coarse_element_length outside (docs/performance.md, measured on
    # EN 50318: 2 m / 60 m gave CPU 0.80x, every statistic within 0.06 %); None: the solver's own
    # (on with ANCF wires in the monolithic and cosim solvers), False: uniform
    graded_mesh: bool | None = None
    coarse_element_length: float = 2.0   # m
    fine_margin: float = 60.0            # m, one EN 50318 span beyond where the strips run
    # wires in dynamics: non-linear ANCF cables, or tensioned beams linearised about the static
    # state (catenary/linearised.py: ~3x faster, sigma within 1 %); statics always uses ANCF
    wire_model: str = "ancf"
    # co-simulation: multibody side
    mb_max_step: float | None = None  # s, largest RK step on the MB side (default h_FE / 4)
    mb_tolerance: float = 1e-6
    interpolation: str = "hermite"

    def uses_graded_mesh(self) -> bool:
        """The graded mesh only where the file asks for it (a graded zone follows the run's stretch,
        so by default each start would solve a static state of its own; docs/performance.md)."""
        return bool(self.graded_mesh)

    def relative_tolerance(self) -> float:
        """Newton's relative tolerance: the one set, else the solver's for its wires
        (``SolverSpec.default_newton_tolerance``: 1e-4 on ANCF wires, 1e-5 on linear ones)."""
        if self.newton_tolerance is not None:
            return self.newton_tolerance
        return SOLVERS.get(self.mode, SOLVERS["monolithic"]).default_newton_tolerance(self.wire_model)


@dataclass(frozen=True)
class AnalysisSettings:
    section: tuple[float, float] | None = None   # m along the line; None: central spans
    filter_hz: float = 20.0


OUTPUT_FILES = ("all", "statistics")


@dataclass(frozen=True)
class OutputSettings:
    solution_file: bool = True
    write_period: float = 0.01   # s, for the viewer's solution file
    files: str = "all"           # all: time series and plots too; statistics: summary.json only (studies)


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
    dimensions: int = 2               # 2: planar model; 3: 3D line and heads (config/three_d.py)
    notes: tuple[str, ...] = ()       # what the run ignored or assumed (resolved_config.json)
    realtime: RealtimeSettings | None = None  # pantocat realtime's loop (config/realtime.py); offline: unused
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

    def meshed_catenary(self) -> CatenaryModel:
        """The catenary as the run meshes it: with ``solver.coarse_element_length``, fine where
        any strip runs (start to start + travel) plus ``solver.fine_margin`` on both sides."""
        if not self.solver.uses_graded_mesh():
            return self.catenary
        xs = [p.start + s.x_offset for p in self.pantographs for s in p.model.strips]
        m, cat = self.solver.fine_margin, self.catenary
        # the zone's ends on the nearest support or dropper outside it: runs with the same mesh
        # share one static state in the cache (its key holds the zone)
        points = np.array(sorted({*cat.support_x, *(x0 + p for x0, ps in zip(cat.support_x, cat.dropper_positions)
                                                    for p in ps)}))
        lo, hi = min(xs) - m, max(xs) + self.travel() + m
        lo = float(points[points <= lo].max()) if (points <= lo).any() else float(points[0])
        hi = float(points[points >= hi].min()) if (points >= hi).any() else float(points[-1])
        return replace(cat, fine_zone=FineZone(lo, hi, self.solver.coarse_element_length))


def with_mode(settings: SolverSettings, mode: str) -> SolverSettings:
    """The same settings for another solver (by name or alias); the wire model becomes that solver's
    default where it does not integrate the one set (the fast solver: tensioned beams)."""
    spec = SOLVERS[ALIASES.get(mode, mode)]
    return replace(settings, mode=spec.name, wire_model=spec.settings_wire_model(settings.wire_model))


def _refuse_flexible_in_2d(r: Reader, dimensions: int, placements: list[PantographPlacement],
                           solver: SolverSettings) -> None:
    """Flexible (Craig-Bampton) bodies exist in the 3D pantograph only: a planar line takes them
    only from a solver that builds the pantographs in a system of their own (the co-simulations)."""
    if SOLVERS[solver.mode].own_pantograph_system:
        return
    for i, pl in enumerate(placements):
        flexible = pl.model.parts_3d_only() if pl.model is not None else ()  # None: its file's problems are named
        if flexible and dimensions != 3:
            r.error(f"pantographs[{i}].model", f"{pl.model.file}: " + NEEDS_3D.format(bodies=", ".join(flexible)))


def _read_pantographs(r: Reader, file: str, catenary: CatenaryModel | None) -> list[PantographPlacement]:
    placements = []
    for p in r.sections("pantographs"):
        pname = p.string("name", default=f"pantograph {len(placements) + 1}")
        model_name = p.string("model")
        start = p.quantity("start", "m", minimum=0.0)
        lateral = read_lateral_input(p)
        mean_force = p.quantity("mean_force", "N", positive=True, default=None)
        p.finish()
        model = None
        if model_name:
            try:
                model = load_pantograph(resolve(model_name, "pantograph", file, file, p.key_path("model")))
            except ConfigError as exc:
                r.problems.extend(exc.problems)
        if catenary is not None and start == start and not 0.0 <= start < catenary.length:
            p.error("start", f"{start:g} m is outside the line (0 to {catenary.length:g} m)")
        placements.append(PantographPlacement(pname, model, start, lateral, mean_force))
    names = [pl.name for pl in placements]
    if len(set(names)) != len(names):
        r.error("pantographs", f"pantograph names must be unique, got {names}")
    return placements


def _read_distance(r: Reader, speed: float) -> float | None:
    if r.has("distance") and r.has("duration"):
        r.error("duration", "give either 'distance' or 'duration', not both")
    if r.has("distance"):
        return r.quantity("distance", "m", positive=True)
    if r.has("duration"):
        return r.quantity("duration", "s", positive=True) * speed
    return None


def _read_contact(r: Reader) -> ContactLaw:
    c = r.section("contact", required=False)
    if c is None:
        return ContactLaw()
    contact = ContactLaw(stiffness=c.parameter("stiffness", "N/m", default=50e3, positive=True),
                         exponent=c.number("exponent", default=1.0, minimum=1.0, maximum=2.0),
                         damping=c.parameter("damping", "N*s/m", default=0.0, minimum=0.0),
                         friction=c.number("friction", default=0.0, minimum=0.0, maximum=1.0))
    c.finish()
    return contact


def _read_solver(r: Reader, placements: list[PantographPlacement], contact: ContactLaw) -> SolverSettings:
    s = r.section("solver", required=False)
    if s is None:
        return SolverSettings()
    if s.has("mode") and s.data["mode"] in ALIASES:   # an older name of a solver
        s.data["mode"] = ALIASES[s.data["mode"]]
    mode = s.choice("mode", tuple(SOLVERS), default="monolithic")  # solvers registered since import too
    spec = SOLVERS.get(mode, SOLVERS["monolithic"])
    solver = SolverSettings(
        mode=mode,
        time_step=s.quantity("time_step", "s", default=1e-3, positive=True, maximum=0.05),
        integrator=s.choice("integrator", INTEGRATORS, default="generalized_alpha"),
        spectral_radius=s.number("spectral_radius", default=0.5, minimum=0.0, maximum=1.0),
        element_length=s.quantity("element_length", "m", default=None, positive=True),
        newton_tolerance=s.number("newton_tolerance", default=None, positive=True),
        modified_newton=s.flag("modified_newton", default=True),
        wire_model=s.choice("wire_model", WIRE_MODELS, default=spec.default_wire_model),
        reduced_integration=s.flag("reduced_integration", default=True),
        threads=s.integer("threads", default=1, minimum=1),
        graded_mesh=s.flag("graded_mesh", default=None),
        coarse_element_length=s.quantity("coarse_element_length", "m", default=2.0, positive=True),
        fine_margin=s.quantity("fine_margin", "m", default=60.0, minimum=0.0),
        mb_max_step=s.quantity("mb_max_step", "s", default=None, positive=True),
        mb_tolerance=s.number("mb_tolerance", default=1e-6, positive=True),
        interpolation=s.choice("interpolation", INTERPOLATIONS, default="hermite"))
    if mode in SOLVERS:
        for key, message in spec.problems(placements, contact, solver.wire_model):
            s.error(key, message)
    s.finish()
    return solver


def _read_analysis(r: Reader, catenary: CatenaryModel | None) -> AnalysisSettings:
    a = r.section("analysis", required=False)
    if a is None:
        return AnalysisSettings()
    section = None
    if a.has("section"):
        sec = a.quantity_list("section", "m", minimum=0.0, length=2)
        if len(sec) == 2 and sec[0] == sec[0] and sec[1] == sec[1]:
            if not sec[0] < sec[1]:
                a.error("section", f"start must be before end, got {sec[0]:g} m to {sec[1]:g} m")
            elif catenary is not None and sec[1] > catenary.length:
                a.error("section", f"ends at {sec[1]:g} m, beyond the line ({catenary.length:g} m)")
            section = (sec[0], sec[1])
    analysis = AnalysisSettings(section=section, filter_hz=a.quantity("filter", "Hz", default=20.0, positive=True))
    a.finish()
    return analysis


def _read_outputs(r: Reader) -> OutputSettings:
    o = r.section("outputs", required=False)
    if o is None:
        return OutputSettings()
    output = OutputSettings(solution_file=o.flag("solution_file", default=True),
                            write_period=o.quantity("write_period", "s", default=0.01, positive=True),
                            files=o.choice("files", OUTPUT_FILES, default="all"))
    o.finish()
    return output


def _check_against_line(r: Reader, catenary: CatenaryModel, speed: float, distance: float | None,
                        placements: list[PantographPlacement]) -> None:
    """Speed below the wave speed, every pantograph on the line for the whole run."""
    c_wave = catenary.contact_wire.wave_speed
    if speed >= c_wave:
        r.error("speed", f"{speed * 3.6:.0f} km/h is at or above the contact wire's wave speed "
                         f"sqrt(T/rho) = {c_wave * 3.6:.0f} km/h: no steady contact is possible")
    if distance is not None:
        for pl in placements:
            if pl.start + distance > catenary.length:
                r.error("distance", f"pantograph '{pl.name}' would run off the line: start {pl.start:g} m "
                                    f"+ {distance:g} m > {catenary.length:g} m")


def _check_mesh(r: Reader, catenary: CatenaryModel, solver: SolverSettings) -> None:
    """A graded mesh coarsens: its coarse elements are no shorter than the fine ones."""
    spec = SOLVERS.get(solver.mode)
    if solver.graded_mesh and spec is not None and not spec.ancf_graded_mesh:
        r.error("solver.graded_mesh", f"mode '{solver.mode}' meshes its line uniformly; remove graded_mesh or use "
                                      "mode 'monolithic' or 'cosim'")
    h = solver.element_length or catenary.element_length
    if solver.uses_graded_mesh() and solver.coarse_element_length < h:
        r.error("solver.coarse_element_length", f"{solver.coarse_element_length:g} m is shorter than the fine "
                                                f"element length ({h:g} m): a graded mesh coarsens away from the run")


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
    placements = _read_pantographs(r, file, catenary)
    distance = _read_distance(r, speed)
    contact = _read_contact(r)
    solver = _read_solver(r, placements, contact)
    analysis = _read_analysis(r, catenary)
    output = _read_outputs(r)
    realtime = read_realtime(r)
    dimensions = read_dimensions(r)
    notes = check_dimensions(r, dimensions, catenary, placements, solver)
    _refuse_flexible_in_2d(r, dimensions, placements, solver)
    r.finish()
    if catenary is not None and speed == speed and len(r.problems) == problems_before:
        _check_against_line(r, catenary, speed, distance, placements)
        _check_mesh(r, catenary, solver)
    r.raise_if_problems()
    cfg = SimulationConfig(name=name, file=file, catenary=catenary, pantographs=tuple(placements), speed=speed,
                           distance=distance, contact=contact, solver=solver, analysis=analysis, output=output,
                           dimensions=dimensions, notes=notes, realtime=realtime, provenance=dict(r.provenance))
    _check_travel(cfg)
    return cfg


def _check_travel(cfg: SimulationConfig) -> None:
    """Every pantograph stays on the line and passes through the analysis section (else its
    statistics have no sample: found after the whole run before this check)."""
    for pl in cfg.pantographs:
        if pl.start + cfg.travel() > cfg.catenary.length:
            raise ConfigError([Problem(cfg.file, "pantographs", f"pantograph '{pl.name}' starting at {pl.start:g} m "
                                       "would run off the line before the analysis section ends; give "
                                       "'distance' or start it earlier")])
    lo, hi = cfg.section()
    for pl in cfg.pantographs:
        end = pl.start + cfg.travel()
        if end <= lo or pl.start >= hi:
            key = "distance" if cfg.distance is not None else "pantographs"
            raise ConfigError([Problem(cfg.file, key, f"pantograph '{pl.name}' runs from {pl.start:g} m to {end:g} m "
                                       f"and never enters the analysis section ({lo:g} m to {hi:g} m); give a "
                                       "longer 'distance', or an 'analysis: section' it passes through")])


def load_simulation(path: str | Path) -> SimulationConfig:
    """Load and validate a simulation file (catenary and pantograph files are resolved relative
    to it, or by the name of a shipped model)."""
    return read_simulation(dict(load_yaml_file(path)), str(path))
