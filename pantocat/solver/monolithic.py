"""Monolithic solver: catenary, pantographs and contacts in one Exudyn system, implicit
generalized-alpha (or Newmark) time integration at a fixed step."""
from __future__ import annotations

import time as _time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from ..catenary.builder import CatenaryHandles, build_catenary
from ..catenary.statics import StaticSolution
from ..config.simulation import SimulationConfig, SolverSettings
from ..contact.moving_contact import MovingContact
from ..pantograph import PantographHandles, build_pantograph
from .result import RunResult, StripSeries
from .drawing import describe_system, unloaded_heights
from .start import divergence_error, static_start, static_tangents, write_solution_to


def dynamic_settings(solver: SolverSettings, end_time: float, start_time: float = 0.0) -> exu.SimulationSettings:
    ss = exu.SimulationSettings()
    ti = ss.timeIntegration
    ti.startTime = start_time
    ti.endTime = end_time
    ti.numberOfSteps = max(1, int(round((end_time - start_time) / solver.time_step)))
    ti.verboseMode = 0
    ti.adaptiveStep = True  # a step that fails Newton is retried at a smaller size, not fatal
    ti.minimumStepSize = solver.time_step / 8  # ...but a diverging model fails fast, not in tiny steps
    ti.newton.useModifiedNewton = solver.modified_newton
    ti.newton.relativeTolerance = solver.newton_tolerance
    ti.newton.absoluteTolerance = 1e-8
    ti.newton.maxIterations = 12  # converging steps take 2-4; more only delays a divergence report
    ti.generalizedAlpha.spectralRadius = solver.spectral_radius
    ti.generalizedAlpha.useNewmark = solver.integrator == "newmark"
    ti.generalizedAlpha.computeInitialAccelerations = True
    ss.linearSolver.solverType = exu.LinearSolverType.EigenSparse
    ss.solution.file.write = False
    ss.solution.sensors.writePeriod = solver.time_step  # uplift sensors store every step
    ss.solution.file.export.velocities = False  # the viewer needs positions only
    ss.solution.file.export.accelerations = False
    ss.show.statistics = False
    ss.show.computationTime = False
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
class Strip:
    pantograph: PantographHandles
    strip: object
    contact: MovingContact
    forces: list
    heights: list


def build_monolithic(cfg: SimulationConfig, static: StaticSolution | None = None):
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
                         n_probes=0, tangents=tangents)
    set_initial_state(mbs, cat, static, state)
    keep = list(cat._keep_alive)
    pantos, strips = [], []
    for p, head in zip(cfg.pantographs, start.head_heights):
        ph = build_pantograph(mbs, p.model, name=p.name, x0=p.start, speed=cfg.speed, head_height=head, keep=keep,
                              rail_level=-cfg.catenary.contact_wire_height)
        pantos.append(ph)
        for sh in ph.strips:
            x0 = p.start + sh.x_offset
            pos = (lambda x0: lambda t: x0 + cfg.speed * t)(x0)
            mc = MovingContact(mbs, cfg.contact, cat.contact_wire, sh, pos, f"{p.name}/{sh.name}")
            strips.append(Strip(ph, sh, mc, [], []))

    # uplift sensors on the CW at the supports (C++ side, stored every step)
    sup_idx = np.arange(len(cat.steady_arms))
    sensors = [mbs.AddSensor(eii.SensorNode(nodeNumber=cat.steady_arms[i].node, storeInternal=True, writeToFile=False,
                                            outputVariableType=exu.OutputVariableType.Displacement))
               for i in sup_idx]
    t_build = _time.perf_counter() - t1
    return dict(SC=SC, mbs=mbs, catenary=cat, pantographs=pantos, strips=strips, sensors=sensors,
                static_support_dy=start.static_support_dy, keep=keep, t_static=start.wall_time, t_build=t_build,
                static=static)


def run_monolithic(cfg: SimulationConfig, progress: Callable[[float, float], None] | None = None,
                   solution_file: str | Path | None = None, static: StaticSolution | None = None) -> RunResult:
    """Run one simulation. ``progress(t, x_leading)`` is called every few steps."""
    m = build_monolithic(cfg, static)
    mbs, SC, strips, pantos = m["mbs"], m["SC"], m["strips"], m["pantographs"]
    h = cfg.solver.time_step
    end = cfg.duration
    times: list[float] = []
    hooks = [hk for ph in pantos for hk in ph.pre_step]
    signal_values = {ph.name: {k: [] for k in ph.signals} for ph in pantos}
    lead = max(cfg.pantographs, key=lambda p: p.start)
    every = max(1, int(0.02 / h))
    last = {"i": 0, "why": ""}

    def record(t_now: float) -> None:
        times.append(t_now)
        for st in strips:
            f, _, _, ys = st.contact.state(mbs)
            st.forces.append(f)
            st.heights.append(ys)
        for ph in pantos:
            for k, fn in ph.signals.items():
                signal_values[ph.name][k].append(fn(mbs))

    planned = int(round(end / h))
    state_time = [0.0]  # time of the state the pre-step sees: the end of the previous step

    def pre_step(mbs_, t):
        # called before each step with t = the step's END time; the state is the previous step's
        if not times or state_time[0] > times[-1] + 0.5 * h:
            record(state_time[0])
        for st in strips:
            st.contact.place(mbs_, t)
        for hk in hooks:
            hk(mbs_, t)
        state_time[0] = t
        last["i"] += 1
        if progress is not None and last["i"] % every == 0:
            progress(t, lead.start + cfg.speed * t)
        if last["i"] > 4 * planned + 100:
            last["why"] = "the step size had to be cut again and again"
            return False  # stops the solver: reported as divergence below
        return True

    mbs.SetPreStepUserFunction(pre_step)
    mbs.Assemble()
    drawing = describe_system(mbs, cfg, m["catenary"], pantos, unloaded_heights(m["static"])) if solution_file else None
    ss = dynamic_settings(cfg.solver, end)
    tmp_solution = write_solution_to(ss, solution_file, cfg.output.write_period)
    solver = exu.MainSolverImplicitSecondOrder()
    t0 = _time.perf_counter()
    try:
        ok = solver.SolveSystem(mbs, ss)
    except Exception as exc:  # Exudyn reports divergence as RuntimeError
        if "USER FUNCTION" in str(exc):
            raise  # a bug in our code, not a diverging model
        ok, why = False, " ".join(str(exc).split()) or type(exc).__name__
    else:
        why = last["why"] or "Newton did not converge"
    t_dyn = _time.perf_counter() - t0
    t_fail = mbs.systemData.GetTime()
    if not ok or not np.isfinite(t_fail) or t_fail < end - 0.5 * h:
        if tmp_solution is not None:
            tmp_solution.unlink(missing_ok=True)
        raise divergence_error(cfg, t_fail, why)
    record(mbs.systemData.GetTime())
    if tmp_solution is not None:
        tmp_solution.replace(solution_file)

    t = np.array(times)
    uplift = np.column_stack([np.asarray(mbs.GetSensorStoredData(s))[:, 2] for s in m["sensors"]])
    sensor_t = np.asarray(mbs.GetSensorStoredData(m["sensors"][0]))[:, 0]
    uplift = np.column_stack([np.interp(t, sensor_t, uplift[:, j]) for j in range(uplift.shape[1])])
    uplift -= m["static_support_dy"][None, :]
    positions = {p.name: p.start + cfg.speed * t for p in cfg.pantographs}
    series = [StripSeries(st.pantograph.name, st.strip.name, st.strip.x_offset, np.array(st.forces),
                          np.array(st.heights)) for st in strips]
    signals = {k: {n: np.array(v) for n, v in d.items()} for k, d in signal_values.items() if d}
    return RunResult(cfg, t, positions, series, np.array(cfg.catenary.support_x), uplift,
                     {"static": m["t_static"], "build": m["t_build"], "dynamics": t_dyn},
                     int(solver.it.currentStepIndex), int(solver.it.newtonStepsCount), signals,
                     str(solution_file) if solution_file else None, drawing=drawing)
