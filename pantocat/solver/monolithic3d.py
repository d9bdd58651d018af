"""Monolithic solver in 3D (``dimensions: 3``): the 3D catenary (:mod:`pantocat.catenary.builder3d`),
lumped pantographs with heads of real width (:mod:`pantocat.pantograph.head3d`) and the 3D moving
contact (:mod:`pantocat.contact.contact3d`) in one Exudyn system; the time integration, its
settings and the static start are the planar solver's (:mod:`pantocat.solver.monolithic`)."""
from __future__ import annotations

import time as _time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from ..catenary.builder3d import build_catenary_3d
from ..catenary.statics3d import StaticSolution3D, find_static_equilibrium_3d
from ..config.simulation import SimulationConfig
from ..contact.contact3d import MovingContact3D
from ..pantograph import build_pantograph
from ..pantograph.head3d import HeadProfile, head_graphics
from .monolithic import dynamic_settings, set_initial_state
from .result import RunResult, StripSeries
from .start import divergence_error, static_start, write_solution_to


@dataclass
class StripSeries3D(StripSeries):
    """A strip's record in 3D: also where on the strip the wire ran and what the head did there."""

    lateral: np.ndarray = None        # m, contact position on the strip from the centre line (+ right)
    zone: np.ndarray = None           # 0 strip, 1 horn, 2 off the bow (pantograph/head3d.py)
    lateral_force: np.ndarray = None  # N, lateral force on the wire (horns)
    head: HeadProfile = None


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


def build_monolithic_3d(cfg: SimulationConfig, static: StaticSolution3D | None = None) -> dict:
    """Static equilibrium of the 3D line with the pantographs pressing, then the dynamic system."""
    t0 = _time.perf_counter()
    n_strips = sum(len(p.model.strips) for p in cfg.pantographs)
    if static is None:
        static = find_static_equilibrium_3d(cfg.catenary, cfg.solver.element_length, n_probes=max(n_strips, 1))
    start = static_start(cfg, static)  # vertical point loads on the 3D line: the planar start
    t_static = _time.perf_counter() - t0

    t1 = _time.perf_counter()
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    cat = build_catenary_3d(mbs, cfg.catenary, static.geometry, static.form, static.cw_profile, static.mw_profile,
                            n_probes=0)
    set_initial_state(mbs, cat, static, start.state)
    keep = list(cat._keep_alive)
    pantos, strips = [], []
    z_cw = static.wire_z("contact_wire")
    for p, head in zip(cfg.pantographs, start.head_heights):
        profiles = [HeadProfile.of(s, p.model.horns) for s in p.model.strips]
        # a crowned strip touches below its centre: raise the head by the profile where the wire runs
        u0 = [float(np.interp(p.start + s.x_offset, static.geometry.node_x, z_cw)) - p.lateral.at(0.0)
              for s in p.model.strips]
        head -= float(np.mean([pr.surface(u)[0] for pr, u in zip(profiles, u0)]))
        ph = build_pantograph(mbs, p.model, name=p.name, x0=p.start, speed=cfg.speed, head_height=head, keep=keep,
                              rail_level=-cfg.catenary.contact_wire_height)
        pantos.append(ph)
        _draw_head(mbs, ph, profiles)
        for sh, prof in zip(ph.strips, profiles):
            pos = (lambda x0: lambda t: x0 + cfg.speed * t)(p.start + sh.x_offset)
            mc = MovingContact3D(mbs, cfg.contact, cat.contact_wire, sh, prof, pos, p.lateral, f"{p.name}/{sh.name}")
            strips.append(dict(pantograph=ph, strip=sh, contact=mc, head=prof, rows=[]))
    sensors = [mbs.AddSensor(eii.SensorNode(nodeNumber=sa.node, storeInternal=True, writeToFile=False,
                                            outputVariableType=exu.OutputVariableType.Displacement))
               for sa in cat.steady_arms]
    return dict(SC=SC, mbs=mbs, catenary=cat, pantographs=pantos, strips=strips, sensors=sensors,
                static_support_dy=start.static_support_dy, keep=keep, t_static=t_static,
                t_build=_time.perf_counter() - t1, static=static)


def run_monolithic_3d(cfg: SimulationConfig, progress: Callable[[float, float], None] | None = None,
                      solution_file: str | Path | None = None, static: StaticSolution3D | None = None) -> RunResult:
    """Run one 3D simulation (same stepping, records and failure reports as the planar solver)."""
    m = build_monolithic_3d(cfg, static)
    mbs, strips, pantos = m["mbs"], m["strips"], m["pantographs"]
    h, end = cfg.solver.time_step, cfg.duration
    times: list[float] = []
    hooks = [hk for ph in pantos for hk in ph.pre_step]
    signal_values = {ph.name: {k: [] for k in ph.signals} for ph in pantos}
    lead = max(cfg.pantographs, key=lambda p: p.start)
    every = max(1, int(0.02 / h))
    planned = int(round(end / h))
    last = {"i": 0, "why": "", "t": 0.0}

    def record(t_now: float) -> None:
        times.append(t_now)
        for st in strips:
            s = st["contact"].state(mbs)
            st["rows"].append((s["vertical"], s["strip_y"], s["u"], s["zone"], s["lateral"]))
        for ph in pantos:
            for k, fn in ph.signals.items():
                signal_values[ph.name][k].append(fn(mbs))

    def pre_step(mbs_, t):
        if not times or last["t"] > times[-1] + 0.5 * h:
            record(last["t"])
        for st in strips:
            st["contact"].place(mbs_, t)
        for hk in hooks:
            hk(mbs_, t)
        last["t"] = t
        last["i"] += 1
        if progress is not None and last["i"] % every == 0:
            progress(t, lead.start + cfg.speed * t)
        if last["i"] > 4 * planned + 100:
            last["why"] = "the step size had to be cut again and again"
            return False
        return True

    mbs.SetPreStepUserFunction(pre_step)
    mbs.Assemble()
    ss = dynamic_settings(cfg.solver, end)
    tmp_solution = write_solution_to(ss, solution_file, cfg.output.write_period)
    solver = exu.MainSolverImplicitSecondOrder()
    t0 = _time.perf_counter()
    try:
        ok = solver.SolveSystem(mbs, ss)
    except Exception as exc:  # Exudyn reports divergence as RuntimeError
        if "USER FUNCTION" in str(exc):
            raise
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
    sensor_t = np.asarray(mbs.GetSensorStoredData(m["sensors"][0]))[:, 0]
    uplift = np.column_stack([np.interp(t, sensor_t, np.asarray(mbs.GetSensorStoredData(s))[:, 2])
                              for s in m["sensors"]])
    uplift -= m["static_support_dy"][None, :]
    positions = {p.name: p.start + cfg.speed * t for p in cfg.pantographs}
    series = []
    for st in strips:
        rows = np.array(st["rows"], dtype=float)
        series.append(StripSeries3D(st["pantograph"].name, st["strip"].name, st["strip"].x_offset, rows[:, 0],
                                    rows[:, 1], lateral=rows[:, 2], zone=rows[:, 3].astype(int),
                                    lateral_force=rows[:, 4], head=st["head"]))
    signals = {k: {n: np.array(v) for n, v in d.items()} for k, d in signal_values.items() if d}
    return RunResult(cfg, t, positions, series, np.array(cfg.catenary.support_x), uplift,
                     {"static": m["t_static"], "build": m["t_build"], "dynamics": t_dyn},
                     int(solver.it.currentStepIndex), int(solver.it.newtonStepsCount), signals,
                     str(solution_file) if solution_file else None, info={"dimensions": 3})
