"""Performance benchmark: real-time factor of the EN 50318 run, cost scaling with line length,
two pantographs. Each case runs in its own process so its peak memory is its own."""
from __future__ import annotations

import json
import multiprocessing as mp
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from ..config.catenary import CatenaryModel
from ..config.registry import KINDS
from ..config.simulation import PantographPlacement, SimulationConfig, load_simulation, with_mode
from .run import simulate


def _case(cfg: SimulationConfig, queue) -> None:
    t0 = time.perf_counter()
    try:
        r = simulate(cfg)
    except Exception as exc:  # reported, not raised: the other cases still run
        queue.put({"error": str(exc)})
        return
    wall = time.perf_counter() - t0
    sim = float(r.time[-1] - r.time[0])
    f = r.total_force(cfg.pantographs[0].name)
    queue.put({
        "wall_s": wall, "dynamics_s": r.wall_time["dynamics"], "static_s": r.wall_time["static"],
        "build_s": r.wall_time["build"], "simulated_s": sim, "rtf": wall / sim, "rtf_dynamics": r.wall_time["dynamics"] / sim,
        "steps": r.steps, "newton_per_step": r.newton_iterations / max(r.steps, 1),
        "peak_memory_MiB": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        "mean_force_N": float(np.mean(f)),
    })


def run_case(cfg: SimulationConfig) -> dict:
    ctx = mp.get_context("spawn")  # a fresh interpreter: peak memory of this case alone
    q = ctx.Queue()
    p = ctx.Process(target=_case, args=(cfg, q))
    p.start()
    out = q.get()
    p.join()
    return out


def with_spans(cfg: SimulationConfig, spans: int) -> SimulationConfig:
    cat: CatenaryModel = cfg.catenary
    cat = replace(cat, span_lengths=(cat.span_lengths[0],) * spans,
                  dropper_positions=(cat.dropper_positions[0],) * spans,
                  presag_at_droppers=(cat.presag_at_droppers[0],) * spans)
    return replace(cfg, catenary=cat, analysis=replace(cfg.analysis, section=None), distance=None)


# the reference (Exudyn's monolithic solver, ANCF wires) and the fast solver
DEFAULT_SOLVERS = ("monolithic", "fast")
# the shipped study each solver's whole `pantocat run` process is timed on (EN 50318, 300 km/h)
PROCESS_STUDIES = {"monolithic": "en50318-300kmh", "fast": "en50318-300kmh-fast",
                   "fast_cosim": "en50318-300kmh-multibody-fast"}  # fast_cosim: the multibody pantograph


def time_process(study: str, statistics_only: bool = False) -> dict:
    """Wall time of the whole ``pantocat run STUDY`` process, timed from outside: interpreter start,
    imports, statics, dynamics, statistics, files (``statistics_only``: summary.json only)."""
    cfg = load_simulation(KINDS["study"] / f"{study}.yaml")
    with tempfile.TemporaryDirectory(prefix="pantocat-bench-") as tmp:
        cmd = [sys.executable, "-m", "pantocat", "run", study, "--out", tmp] + (["--statistics-only"] if statistics_only else [])
        env = dict(os.environ, EXUDYN_SUPPRESS_UI_WINDOW_OPEN="1", MPLBACKEND="Agg")
        t0 = time.perf_counter()
        p = subprocess.run(cmd, capture_output=True, text=True, env=env)
        wall = time.perf_counter() - t0
        if p.returncode != 0:
            return {"study": study, "error": (p.stderr or p.stdout).strip().splitlines()[-1:]}
        mean = json.loads((Path(tmp) / "summary.json").read_text())["pantographs"][0]["stats"]["mean_N"]
    return {"study": study, "statistics_only": statistics_only, "process_wall_s": wall,
            "simulated_s": cfg.duration, "process_rtf": wall / cfg.duration, "mean_force_N": mean}


def benchmark(quick: bool = False, progress=None, solvers: tuple[str, ...] = DEFAULT_SOLVERS,
              only: tuple[str, ...] | None = None) -> dict:
    """All cases for each solver; ``quick`` shortens the runs (for a smoke test, not for the figures).
    With the monolithic solver, the EN 50318 case also runs in 3D (``en50318_300kmh_3d``, the same
    files with ``dimensions: 3``) beside the planar one. ``only``: run just these case names."""
    base = load_simulation(KINDS["study"] / "en50318-300kmh.yaml")
    base = replace(base, output=replace(base.output, solution_file=False))
    cases = {"en50318_300kmh": base}
    for n in (5, 10, 20):
        c = with_spans(base, n)
        # same travel for every size: cost per simulated second, not per line length
        cases[f"spans_{n}"] = replace(c, distance=(100.0 if quick else 250.0))
    cases["two_pantographs"] = replace(
        base, distance=None, pantographs=(PantographPlacement("leading", base.pantographs[0].model, 210.0),
                                          PantographPlacement("trailing", base.pantographs[0].model, 10.0)))
    if quick:
        cases["en50318_300kmh"] = replace(base, distance=60.0)
        cases["two_pantographs"] = replace(cases["two_pantographs"], distance=60.0)
    jobs = [(solver, name, replace(cfg, solver=with_mode(cfg.solver, solver)))
            for solver in solvers for name, cfg in cases.items()]
    if "monolithic" in solvers:  # 3D: the monolithic solver only
        c3 = load_simulation(KINDS["study"] / "en50318-300kmh-3d.yaml")
        c3 = replace(c3, output=replace(c3.output, solution_file=False), distance=cases["en50318_300kmh"].distance)
        jobs.insert(solvers.index("monolithic") * len(cases) + 1, ("monolithic", "en50318_300kmh_3d", c3))
    if only:
        jobs = [j for j in jobs if j[1] in only]
    results: dict[str, dict] = {}
    for i, (solver, name, cfg) in enumerate(jobs):
        key = f"{solver}/{name}"
        if progress:
            progress(i, len(jobs), key)
        results[key] = run_case(cfg)
        results[key].update(solver=solver, spans=len(cfg.catenary.span_lengths), pantographs=len(cfg.pantographs))
    processes = {}
    for solver in solvers:
        if solver in PROCESS_STUDIES and not quick:
            for stats_only in (False, True):
                key = f"{solver}/{PROCESS_STUDIES[solver]}" + (" --statistics-only" if stats_only else "")
                if progress:
                    progress(len(jobs), len(jobs), f"process {key}")
                processes[key] = time_process(PROCESS_STUDIES[solver], stats_only)
    ns = np.array([5, 10, 20], dtype=float)
    exponent, scaling = {}, {}
    planar, three_d = results.get("monolithic/en50318_300kmh", {}), results.get("monolithic/en50318_300kmh_3d", {})
    cost_3d = {k: three_d[k] / planar[k] for k in ("wall_s", "dynamics_s") if k in planar and k in three_d}
    for solver in solvers:
        if only and not all(f"spans_{n}" in only for n in (5, 10, 20)):
            continue
        cost = np.array([results[f"{solver}/spans_{n}"].get("rtf_dynamics", np.nan) for n in (5, 10, 20)])
        exponent[solver] = float(np.polyfit(np.log(ns), np.log(cost), 1)[0]) if np.all(np.isfinite(cost)) else float("nan")
        scaling[solver] = {n: float(c / cost[0]) for n, c in zip((5, 10, 20), cost)}
    return {
        "machine": {"cpu": platform.processor() or platform.machine(), "cores": mp.cpu_count(),
                    "python": platform.python_version()},
        "cases": results,
        "processes": processes,
        "cost_exponent_5_to_20_spans": exponent,
        "scaling_relative_to_5_spans": scaling,
        "cost_3d_over_planar": cost_3d,  # Exudyn ANCF, EN 50318 at 300 km/h, same line and pantograph
        "quick": quick,
    }
