"""``pantocat realtime``: from the simulation file and the rig's address to a finished loop (a run's
result folder plus ``realtime.json``)."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from ..config.registry import resolve
from ..config.simulation import SimulationConfig, load_simulation
from ..errors import ConfigError, Problem
from ..post.output import write_json
from ..solver.result import RunResult, StripSeries
from ..studies.run import write_result_folder
from .loop import HOLD_FRACTION, Loop, Outcome, RigError, connect, estimate_step
from .model import LoopCatenary, loop_config
from .report import loop_report
from .transport import open_end, parse_address, real_time_priority


def check_rate(cfg: SimulationConfig, cost: np.ndarray) -> None:
    """Refuse a rate whose period the measured step would not fit in (exit 2)."""
    rt, median = cfg.realtime, float(np.median(cost))
    if median > HOLD_FRACTION * rt.period:
        most = HOLD_FRACTION / median
        raise ConfigError([Problem(cfg.file, "realtime.rate", f"{rt.rate:g} Hz leaves {rt.period * 1e3:.3g} ms a step; "
                                   f"this line's step took {median * 1e3:.3g} ms (median of {cost.size} steps "
                                   f"measured now), so at most ~{most:.0f} Hz can be held on this machine")])


def realtime_command(simulation: str, rig: str, out: str | None, priority: int | None = None) -> int:
    """The loop against the rig at ``rig``; 0 when it ran to its end, 1 after a safe stop.
    ``priority``: run under the FIFO real-time scheduler (``transport.real_time_priority``)."""
    address = parse_address(rig, "--rig")
    real_time_priority(priority, "--fifo-priority")
    path = resolve(simulation, "study")
    cfg = loop_config(load_simulation(path))
    folder = Path(out or f"out/{Path(path).stem}-realtime")
    steps = int(round(cfg.duration * cfg.realtime.rate))
    print(f"{cfg.name}: {steps} steps at {cfg.realtime.rate:g} Hz against {address} ({cfg.realtime.drive}-driven); "
          "warming up", file=sys.stderr, flush=True)
    cat = LoopCatenary(cfg)
    cost = estimate_step(cat)
    check_rate(cfg, cost)
    try:
        end = open_end(address, listen=False)
    except OSError as exc:
        raise RigError(f"cannot open the rig link {address}: {exc}") from None
    try:
        loop = Loop(cat, end, str(address), steps)
        loop.start(connect(end, str(address), cat, cfg.realtime.connect_timeout))
        print(f"connected to {address}; looping {cfg.duration:.2f} s", file=sys.stderr, flush=True)
        outcome = loop.run()
    finally:
        end.close()
    report = loop_report(outcome, cfg, str(address), cost)
    write_json(folder / "realtime.json", report)
    whole = _reached_section(cfg, outcome.done * cat.h)
    if whole:
        write_result_folder(run_result(cat, outcome, cost), folder, cfg)
    _print(report, folder, whole)
    if outcome.stopped:
        print(f"pantocat: the loop stopped safely at t = {outcome.done * cat.h:.3f} s: {outcome.stopped}",
              file=sys.stderr)
        return 1
    return 0


def _reached_section(cfg: SimulationConfig, t: float) -> bool:
    """Whether every pantograph entered the analysis section by t (else no statistics exist)."""
    lo = cfg.section()[0]
    return all(p.start + cfg.speed * t > lo + 2 * cfg.speed * cfg.realtime.period for p in cfg.pantographs)


def _filled(x: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Columns with their missing samples (a message never received) interpolated in time."""
    x = x.copy()
    for j in range(x.shape[1]):
        ok = ~np.isnan(x[:, j])
        if ok.any() and not ok.all():
            x[~ok, j] = np.interp(t[~ok], t[ok], x[ok, j])
    return x


def run_result(cat: LoopCatenary, out: Outcome, cost: np.ndarray) -> RunResult:
    """The loop as a run (the same summary, time series and report as ``pantocat run``), cut at a
    safe stop."""
    cfg, n = cat.cfg, out.done + 1
    t = np.arange(n) * cat.h
    measured = _filled(out.measured[:n], t)
    force, height = (measured, out.height[:n]) if cat.drive == "force" else (out.force[:n], measured)
    series = [StripSeries(p.name, s.name, s.x_offset, force[:, j].copy(), height[:, j].copy())
              for j, (p, s) in enumerate(cat.strips)]
    return RunResult(config=cfg, time=t, positions={p.name: p.start + cfg.speed * t for p in cfg.pantographs},
                     strips=series, support_x=np.array(cfg.catenary.support_x), support_uplift=out.uplift[:n],
                     wall_time={"dynamics": out.wall, "step_estimate": float(np.median(cost)) * n},
                     steps=out.done, newton_iterations=cat.iterations,
                     info={"solver": "fast catenary in the real-time loop", "coordinates": cat.model.size})


def _print(report: dict, folder: Path, whole: bool) -> None:
    lat = report["latency"]
    print(f"loop: {report['steps_done']}/{report['steps']} steps at {report['measured_rate_Hz']:.1f} Hz measured; "
          f"latency median {lat['median_ms']:.3f} ms, p99 {lat['p99_ms']:.3f}, p99.9 {lat['p99_9_ms']:.3f}, "
          f"max {lat['max_ms']:.3f}; overruns {report['overruns']} ({report['overrun_pct']:.3f} %), "
          f"bridged {report['bridged_steps']}, late {report['late_messages']}, lost {report['lost_messages']}")
    print(f"wrote {folder}/summary.json, realtime.json and the run's files" if whole else
          f"wrote {folder}/realtime.json (the loop stopped before the analysis section: no statistics)")
