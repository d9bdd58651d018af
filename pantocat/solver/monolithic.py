"""Monolithic solver: catenary, pantographs and contacts in one Exudyn system, implicit
generalized-alpha (or Newmark) time integration at a fixed step; planar or 3D (``dimensions: 3``).

One assembly for both dimensions: the catenary is built with the cable element of the run's
dimensions (:func:`pantocat.catenary.cable3d.cable_element`; in 3D the wires on their stagger, held
laterally by the registration arms), the pantographs with the bodies module of the dimensions
(lumped chains, or the multibody linkage of planar or 3D bodies), and every strip gets the one
moving contact (:class:`pantocat.contact.moving_contact.MovingContact`): on a 3D line with the
strip's real width and horns (:mod:`pantocat.pantograph.head3d`), on a planar one flat."""
from __future__ import annotations

import sys
import time as _time
from dataclasses import dataclass, field

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from ..catenary.builder import add_catenary_droppers, build_catenary
from ..catenary.cable3d import cable_element
from ..catenary.handles import CatenaryHandles
from ..catenary.statics import StaticSolution
from ..config.simulation import PantographPlacement, SimulationConfig, SolverSettings
from ..contact.moving_contact import FLAT, MovingContact
from ..exudyn_settings import quiet_settings
from ..pantograph import PantographHandles, StripHandles, build_pantograph, kind_of
from ..pantograph.head3d import HeadProfile, head_graphics
from .result import RunResult, StripSeries
from .drawing import describe_system, unloaded_heights
from .scaffold import RunScaffold, SignalRecorder
from .start import static_start, static_tangents
from .threads import threads_for


def dynamic_settings(solver: SolverSettings, end_time: float, start_time: float = 0.0) -> exu.SimulationSettings:
    ss = quiet_settings()
    ti = ss.timeIntegration
    ti.startTime = start_time
    ti.endTime = end_time
    ti.numberOfSteps = max(1, int(round((end_time - start_time) / solver.time_step)))
    ti.adaptiveStep = True  # a step that fails Newton is retried at a smaller size, not fatal
    ti.minimumStepSize = solver.time_step / 8  # ...but a diverging model fails fast, not in tiny steps
    ti.newton.useModifiedNewton = solver.modified_newton
    ti.newton.relativeTolerance = solver.relative_tolerance()
    ti.newton.absoluteTolerance = 1e-8
    ti.newton.maxIterations = 12  # converging steps take 2-4; more only delays a divergence report
    ti.generalizedAlpha.spectralRadius = solver.spectral_radius
    ti.generalizedAlpha.useNewmark = solver.integrator == "newmark"
    ti.generalizedAlpha.computeInitialAccelerations = True
    ss.linearSolver.solverType = exu.LinearSolverType.EigenSparse
    ss.solution.sensors.writePeriod = solver.time_step  # uplift sensors store every step
    ss.solution.file.export.velocities = False  # the viewer needs positions only
    ss.solution.file.export.accelerations = False
    return ss


def set_initial_state(mbs: exu.MainSystem, catenary: CatenaryHandles, static: StaticSolution,
                      state: dict[int, np.ndarray]) -> None:
    """Start the dynamic model's wires from a static state of the (identical) static model."""
    pairs = [(static.handles.contact_wire, catenary.contact_wire)]
    if catenary.messenger_wire is not None:
        pairs.append((static.handles.messenger_wire, catenary.messenger_wire))
    for src, dst in pairs:
        for ns, nd in zip(src.nodes, dst.nodes):
            mbs.SetNodeParameter(nd, 'initialCoordinates', [float(v) for v in state[ns]])


@dataclass
class StripSeries3D(StripSeries):
    """A strip's record in 3D: also where on the strip the wire ran and what the head did there."""

    lateral: np.ndarray = None        # m, contact position on the strip from the centre line (+ right)
    zone: np.ndarray = None           # 0 strip, 1 horn, 2 off the bow (pantograph/head3d.py)
    lateral_force: np.ndarray = None  # N, lateral force on the wire (horns)
    head: HeadProfile = None


@dataclass
class Strip:
    """One contact strip on the line and what is recorded of it."""

    pantograph: PantographHandles
    strip: StripHandles
    contact: MovingContact
    rows: list = field(default_factory=list)

    def record(self, mbs: exu.MainSystem) -> None:
        s = self.contact.state(mbs)
        self.rows.append((s.vertical, s.strip_y, s.u, s.zone, s.lateral))

    def series(self) -> StripSeries:
        rows = np.array(self.rows, dtype=float).reshape(-1, 5)
        args = (self.pantograph.name, self.strip.name, self.strip.x_offset, rows[:, 0], rows[:, 1])
        if self.contact.wire.cable.lateral is None:
            return StripSeries(*args)
        return StripSeries3D(*args, lateral=rows[:, 2], zone=rows[:, 3].astype(int), lateral_force=rows[:, 4],
                             head=self.contact.head)


@dataclass
class MonolithicSystem:
    """The dynamic system built by :func:`build_monolithic`, ready to assemble."""

    SC: exu.SystemContainer
    mbs: exu.MainSystem
    catenary: CatenaryHandles
    pantographs: list[PantographHandles]
    strips: list[Strip]
    sensors: list[int]                 # uplift of the CW at each support
    static_support_dy: np.ndarray      # m, the uplift reference
    keep: list                         # symbolic user functions: must outlive the system
    t_static: float                    # s
    t_build: float                     # s
    static: StaticSolution


def head_profiles(p: PantographPlacement, cat: CatenaryHandles) -> list[HeadProfile]:
    """The surface of each strip across the track: its width, crown and horns on a line with a
    lateral field; flat on a planar one."""
    if cat.contact_wire.cable.lateral is None:
        return [FLAT] * len(p.model.strips)
    return [HeadProfile.of(s, p.model.horn_profile) for s in p.model.strips]


def touch_height(p: PantographPlacement, static: StaticSolution, profiles: list[HeadProfile]) -> float:
    """How far the head surface lies below the strip's centre where the wire runs at the start (a
    crowned strip touches below its centre: the head is raised by this)."""
    if all(pr is FLAT for pr in profiles):
        return 0.0
    z_cw = static.wire_z("contact_wire")
    u0 = [float(np.interp(p.start + s.x_offset, static.geometry.node_x, z_cw)) - p.lateral.at(0.0)
          for s in p.model.strips]
    return float(np.mean([pr.surface(u)[0] for pr, u in zip(profiles, u0)]))


def _draw_head(mbs: exu.MainSystem, ph, profiles: list[HeadProfile]) -> None:
    """Show the strips and horns in Exudyn's viewer on the head's mass (a lumped head moves
    vertically only, so the viewer draws it at its start position, as in the planar model)."""
    head_node = ph.strips[0].node
    for i in reversed(range(mbs.systemData.NumberOfObjects())):  # the pantograph was added last
        o = mbs.GetObject(i)
        if o.get('objectType') == 'Mass1D' and int(o.get('nodeNumber', -1)) == int(head_node):
            mbs.SetObjectParameter(i, 'VgraphicsData', [g for s, pr in zip(ph.strips, profiles)
                                                        for g in head_graphics(pr, s.x_offset)])
            mbs.SetObjectParameter(i, 'Vshow', True)
            return


def _add_pantographs(mbs: exu.MainSystem, cfg: SimulationConfig, cat: CatenaryHandles, start,
                     keep: list) -> tuple[list[PantographHandles], list[Strip]]:
    """Every pantograph at its static start, and one moving contact per strip."""
    pantos, strips = [], []
    for p, head in zip(cfg.pantographs, start.head_heights):
        profiles = head_profiles(p, cat)
        head -= touch_height(p, start.static, profiles)
        ph = build_pantograph(mbs, p.model, name=p.name, x0=p.start, speed=cfg.speed, head_height=head, keep=keep,
                              rail_level=-cfg.catenary.contact_wire_height, dimensions=cat.dimensions)
        pantos.append(ph)
        if not kind_of(p.model).draws_own_head and profiles[0] is not FLAT:  # a multibody head draws its own strips
            _draw_head(mbs, ph, profiles)
        for sh, prof in zip(ph.strips, profiles):
            pos = (lambda x0: lambda t: x0 + cfg.speed * t)(p.start + sh.x_offset)
            mc = MovingContact(mbs, cfg.contact, cat.contact_wire, sh, pos, f"{p.name}/{sh.name}", prof, p.lateral)
            strips.append(Strip(ph, sh, mc))
    return pantos, strips


def build_monolithic(cfg: SimulationConfig, static: StaticSolution | None = None) -> MonolithicSystem:
    """Static equilibrium (with the pantographs pressing at their start positions), then the
    dynamic system. Returns everything the stepping loop needs."""
    start = static_start(cfg, static)
    static, state = start.static, start.state

    t1 = _time.perf_counter()
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    # about the loaded start state: an exact equilibrium of the linear wires from the first step
    tangents = static_tangents(static, state) if cfg.solver.wire_model == "tensioned_beam" else None
    cat = build_catenary(mbs, cfg.catenary, static.geometry, static.form, static.cw_profile, static.mw_profile,
                         n_probes=0, tangents=tangents, cable=cable_element(cfg.dimensions),
                         reduced_integration=cfg.solver.reduced_integration, with_droppers=False)
    set_initial_state(mbs, cat, static, state)
    keep = list(cat.keep_alive)
    pantos, strips = _add_pantographs(mbs, cfg, cat, start, keep)
    add_catenary_droppers(mbs, cat, static.form)  # user-function items last: threads need it (solver/threads.py)
    keep.extend(cat.keep_alive)

    # uplift sensors on the CW at the supports (C++ side, stored every step)
    sensors = [mbs.AddSensor(eii.SensorNode(nodeNumber=arm.node, storeInternal=True, writeToFile=False,
                                            outputVariableType=exu.OutputVariableType.Displacement))
               for arm in cat.steady_arms]
    t_build = _time.perf_counter() - t1
    return MonolithicSystem(SC, mbs, cat, pantos, strips, sensors, start.static_support_dy, keep, start.wall_time,
                            t_build, static)


class _Stepping:
    """The pre-step function of the run: records the state the step starts from, moves the
    contacts, calls the pantographs' hooks, reports progress and stops a run whose step size
    keeps being cut."""

    def __init__(self, m: MonolithicSystem, scaffold: RunScaffold, signals: SignalRecorder):
        self.m, self.scaffold, self.signals = m, scaffold, signals
        cfg = scaffold.cfg
        self.h = cfg.solver.time_step
        self.planned = int(round(cfg.duration / self.h))
        self.hooks = [hk for ph in m.pantographs for hk in ph.pre_step]
        self.times: list[float] = []
        self.state_time = 0.0  # time of the state the pre-step sees: the end of the previous step
        self.calls = 0
        self.why = ""

    def record(self, t_now: float) -> None:
        self.times.append(t_now)
        for st in self.m.strips:
            st.record(self.m.mbs)
        self.signals.record(self.m.mbs)

    def __call__(self, mbs_, t):
        # called before each step with t = the step's END time; the state is the previous step's
        if not self.times or self.state_time > self.times[-1] + 0.5 * self.h:
            self.record(self.state_time)
        for st in self.m.strips:
            st.contact.place(mbs_, t)
        for hk in self.hooks:
            hk(mbs_, t)
        self.state_time = t
        self.calls += 1
        self.scaffold.report(self.calls, t)
        if self.calls > 4 * self.planned + 100:
            self.why = "the step size had to be cut again and again"
            return False  # stops the solver: reported as divergence
        return True


# Exudyn's solver timers (show.computationTime), off by default: normal runs keep Exudyn's settings
# unchanged; a benchmark process turns them on for its own runs (collect_exudyn_timers).
_TIMERS = {"on": False}
TIMER_NAMES = ("ODE2RHS", "newtonIncrement", "factorization", "jacobianODE2", "python", "total")


def collect_exudyn_timers(on: bool = True) -> None:
    """Carry Exudyn's timer breakdown out of every following monolithic run of this process in
    ``RunResult.info["exudyn_timers"]`` (s per timer; measuring costs a little, so off by default)."""
    _TIMERS["on"] = on


def _timers(solver: exu.MainSolverImplicitSecondOrder) -> dict[str, float]:
    return {name: float(getattr(solver.timer, name)) for name in TIMER_NAMES}


def _support_uplift(m: MonolithicSystem, t: np.ndarray) -> np.ndarray:
    """CW rise above its static height at every support (m), at the recorded times."""
    uplift = np.column_stack([np.asarray(m.mbs.GetSensorStoredData(s))[:, 2] for s in m.sensors])
    sensor_t = np.asarray(m.mbs.GetSensorStoredData(m.sensors[0]))[:, 0]
    uplift = np.column_stack([np.interp(t, sensor_t, uplift[:, j]) for j in range(uplift.shape[1])])
    return uplift - m.static_support_dy[None, :]


def run(cfg: SimulationConfig, scaffold: RunScaffold, static: StaticSolution | None = None) -> RunResult:
    """Run one simulation in one Exudyn system."""
    info = {"dimensions": 3} if cfg.dimensions == 3 else None
    return run_system(cfg, scaffold, build_monolithic(cfg, static), info=info)


def run_system(cfg: SimulationConfig, scaffold: RunScaffold, m: MonolithicSystem, info: dict | None = None) -> RunResult:
    """Step a built system to the end of the run."""
    signals = SignalRecorder(m.pantographs)
    stepping = _Stepping(m, scaffold, signals)
    m.mbs.SetPreStepUserFunction(stepping)
    m.mbs.Assemble()
    drawing = (describe_system(m.mbs, cfg, m.catenary, m.pantographs, unloaded_heights(m.static))
               if scaffold.solution_file else None)  # what pictures of the solution file need
    h, end = cfg.solver.time_step, cfg.duration
    ss = dynamic_settings(cfg.solver, end)
    scaffold.write_solution(ss)
    ss.show.computationTime = _TIMERS["on"]  # prints nothing at verboseMode 0 (quiet_settings)
    ss.parallel.numberOfThreads, why = threads_for(m.mbs, cfg.solver.threads)
    if why:
        print(f"pantocat: stepping on 1 thread, not {cfg.solver.threads}: {why}", file=sys.stderr)
    if cfg.solver.threads > 1:
        info = {**(info or {}), "threads": ss.parallel.numberOfThreads}
    solver = exu.MainSolverImplicitSecondOrder()
    t0 = _time.perf_counter()
    outcome = {"ok": True, "why": ""}
    with scaffold.solving(outcome):
        outcome["ok"] = solver.SolveSystem(m.mbs, ss)
    t_dyn = _time.perf_counter() - t0
    t_fail = m.mbs.systemData.GetTime()
    if not outcome["ok"] or not np.isfinite(t_fail) or t_fail < end - 0.5 * h:
        raise scaffold.diverged(t_fail, outcome["why"] or stepping.why or "Newton did not converge")
    stepping.record(m.mbs.systemData.GetTime())
    scaffold.keep_solution()

    if _TIMERS["on"]:
        info = {**(info or {}), "exudyn_timers": _timers(solver)}
    t = np.array(stepping.times)
    series = [st.series() for st in m.strips]
    return scaffold.result(t, series, _support_uplift(m, t), {"static": m.t_static, "build": m.t_build,
                                                            "dynamics": t_dyn},
                           int(solver.it.currentStepIndex), int(solver.it.newtonStepsCount), signals.arrays(),
                           info=info, drawing=drawing)
