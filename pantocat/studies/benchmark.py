"""Performance benchmark: real-time factor of the EN 50318 run, cost scaling with line length,
two pantographs; with a fast solver also its figures against their targets (``target_figures``): the step time,
5 -> 50 spans and four pantographs, the multibody pantograph on the fast catenary against the
monolithic run, a 100-case sweep on two warm workers against one process per case. Each case runs
in its own process so its peak memory is its own; whole processes are timed from outside, with
their CPU time (the load of a shared machine inflates wall times, not CPU times)."""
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
from ..post.tables import TIMER_KEYS
from .run import simulate


def _case(cfg: SimulationConfig, queue) -> None:
    from ..post.summary import summarize

    from ..solver.monolithic import collect_exudyn_timers

    collect_exudyn_timers(True)  # this process is the case's own: the timers stay out of normal runs
    t0, c0 = time.perf_counter(), time.process_time()
    try:
        r = simulate(cfg)
    except Exception as exc:  # reported, not raised: the other cases still run
        queue.put({"error": str(exc)})
        return
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    sim = float(r.time[-1] - r.time[0])
    f = r.total_force(cfg.pantographs[0].name)
    try:
        stats = summarize(r)["pantographs"][0]["stats"]
    except ValueError:  # no analysis section on this stretch
        stats = {}
    queue.put({
        "wall_s": wall, "cpu_s": cpu, "dynamics_s": r.wall_time["dynamics"], "static_s": r.wall_time["static"],
        "build_s": r.wall_time["build"], "kernel_load_s": r.wall_time.get("kernel_load", 0.0), "simulated_s": sim,
        "rtf": wall / sim, "rtf_dynamics": r.wall_time["dynamics"] / sim,
        "steps": r.steps, "dynamics_ms_per_step": 1e3 * r.wall_time["dynamics"] / max(r.steps, 1),
        "newton_per_step": r.newton_iterations / max(r.steps, 1),
        "peak_memory_MiB": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        "mean_force_N": float(np.mean(f)), "stats": stats, "load_average": os.getloadavg()[0],
        **_timer_shares(r.info.get("exudyn_timers")),
    })


def _timer_shares(timers: dict | None) -> dict:
    """Exudyn's timer breakdown of one run (s), and each timer's share of Exudyn's total."""
    if not timers or timers.get("total", 0.0) <= 0.0:
        return {}
    total = timers["total"]
    return {"exudyn_timers_s": timers,
            "exudyn_timer_shares": {key: timers[name] / total for name, key in TIMER_KEYS.items()}}


def run_case(cfg: SimulationConfig) -> dict:
    ctx = mp.get_context("spawn")  # a fresh interpreter: peak memory of this case alone
    q = ctx.Queue()
    p = ctx.Process(target=_case, args=(cfg, q))
    p.start()
    out = q.get()
    p.join()
    return out


# the fast solver's cases last seconds, so each runs 3 times and the quickest dynamics is kept:
# single timings of one case spread by +-5 % here, enough to move the cost exponent by +-0.04
CASE_REPEATS = {"fast": 3}


def best_of(cfg: SimulationConfig, repeats: int) -> dict:
    """The run (each in its own process) with the shortest dynamics of ``repeats``; all their
    dynamics times beside it."""
    runs = [run_case(cfg) for _ in range(repeats)]
    ok = [r for r in runs if "error" not in r]
    if not ok:
        return runs[0]
    best = dict(min(ok, key=lambda r: r["dynamics_s"]))
    best["dynamics_all_s"] = [r["dynamics_s"] for r in ok]
    return best


def with_spans(cfg: SimulationConfig, spans: int) -> SimulationConfig:
    cat: CatenaryModel = cfg.catenary
    cat = replace(cat, span_lengths=(cat.span_lengths[0],) * spans,
                  dropper_positions=(cat.dropper_positions[0],) * spans,
                  presag_at_droppers=(cat.presag_at_droppers[0],) * spans)
    return replace(cfg, catenary=cat, analysis=replace(cfg.analysis, section=None), distance=None)


# the reference (Exudyn's monolithic solver, ANCF wires) and the fast solver
DEFAULT_SOLVERS = ("monolithic", "fast")
SPANS_FAST = (5, 10, 20, 50)  # the fast solver also runs the 3 km line (its cost 5 -> 50 spans)
# the shipped study each solver's whole `pantocat run` process is timed on (EN 50318, 300 km/h)
PROCESS_STUDIES = {"monolithic": "en50318-300kmh", "fast": "en50318-300kmh-fast",
                   "fast_cosim": "en50318-300kmh-multibody-fast"}  # fast_cosim: the multibody pantograph
# timed beside the solver's study (alternated with it): the fast solver in 3D, against planar
PROCESS_STUDIES_3D = {"fast": "en50318-300kmh-3d-fast"}


PROCESS_REPEATS = 5  # each whole process is timed this often: a shared machine's single timings spread by 2x


def time_process(study: str, statistics_only: bool = False, repeats: int = PROCESS_REPEATS) -> dict:
    """Wall time of the whole ``pantocat run STUDY`` process, timed from outside ``repeats`` times:
    interpreter start, imports, statics, dynamics, statistics, files (``statistics_only``:
    summary.json only). The median is the figure; min and max beside it."""
    return time_processes((study,), statistics_only, repeats)[study]


def time_processes(studies: tuple[str, ...], statistics_only: bool = False, repeats: int = PROCESS_REPEATS) -> dict:
    """``time_process`` of several studies, their runs alternated (A, B, A, B, ...: a neighbour's
    load, which shifts within minutes, falls on each alike, so their ratio holds); per study."""
    runs: dict[str, dict] = {s: {"walls": [], "cpus": [], "loads": []} for s in studies}
    failed: dict[str, dict] = {}
    for _ in range(repeats):
        for study in studies:
            if study in failed:
                continue
            with tempfile.TemporaryDirectory(prefix="pantocat-bench-") as tmp:
                cmd = [sys.executable, "-m", "pantocat", "run", study, "--out", tmp] + \
                    (["--statistics-only"] if statistics_only else [])
                run = _timed(cmd)
                if "error" in run:
                    failed[study] = {"study": study, **run}
                    continue
                runs[study]["mean"] = json.loads((Path(tmp) / "summary.json").read_text())["pantographs"][0]["stats"]["mean_N"]
            for key, name in (("walls", "wall_s"), ("cpus", "cpu_s"), ("loads", "load_average")):
                runs[study][key].append(run[name])
    out = dict(failed)
    for study, r in runs.items():
        if study in failed:
            continue
        cfg = load_simulation(KINDS["study"] / f"{study}.yaml")
        wall = float(np.median(r["walls"]))
        out[study] = {"study": study, "statistics_only": statistics_only, "process_wall_s": wall,
                      "process_wall_all_s": r["walls"], "process_cpu_s": float(np.median(r["cpus"])),
                      "process_cpu_all_s": r["cpus"], "load_average": max(r["loads"]),
                      "load_average_all": r["loads"], "simulated_s": cfg.duration,
                      "process_rtf": wall / cfg.duration, "process_rtf_min": min(r["walls"]) / cfg.duration,
                      "mean_force_N": r["mean"]}
    return out


def _timed(cmd: list[str]) -> dict:
    """Wall and CPU time (user + sys of the child processes) of a command, timed from outside."""
    # a user's shell: EXUDYN_SUPPRESS_UI_WINDOW_OPEN (set by the test runs, .ci/run) makes Exudyn
    # import matplotlib at its own import (0.2-0.7 s of CPU here); a run opens no window without it
    env = {k: v for k, v in os.environ.items() if k != "EXUDYN_SUPPRESS_UI_WINDOW_OPEN"}
    env["MPLBACKEND"] = "Agg"
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    load, t0 = os.getloadavg()[0], time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        return {"error": (p.stderr or p.stdout).strip().splitlines()[-1:]}
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"wall_s": wall, "cpu_s": cpu, "load_average": load}


def _long_line(base: SimulationConfig, quick: bool) -> list[tuple[str, SimulationConfig]]:
    """50 spans (3 km), the same travel as the other line lengths, alone and with four pantographs."""
    line = replace(with_spans(base, 50), distance=(100.0 if quick else 250.0))
    m = base.pantographs[0].model
    four = tuple(PantographPlacement(f"p{i}", m, 10.0 + 200.0 * i) for i in range(4))
    return [("spans_50", line), ("spans_50_four_pantographs", replace(line, pantographs=four))]


def _processes(solvers: tuple[str, ...], progress, n_jobs: int) -> dict:
    """Each solver's study (and its 3D one) as whole ``pantocat run`` processes, with every file and
    statistics only, keyed ``solver/study[ --statistics-only]``."""
    processes = {}
    for solver in solvers:
        if solver not in PROCESS_STUDIES:
            continue
        studies = (PROCESS_STUDIES[solver],) + ((PROCESS_STUDIES_3D[solver],) if solver in PROCESS_STUDIES_3D else ())
        for stats_only in (False, True):
            flag = " --statistics-only" if stats_only else ""
            if progress:
                progress(n_jobs, n_jobs, f"process {solver}/{' + '.join(studies)}{flag}")
            for study, timed in time_processes(studies, stats_only).items():
                processes[f"{solver}/{study}{flag}"] = timed
    return processes


def _warm_up(base: SimulationConfig, solvers: tuple[str, ...]) -> dict:
    """A short fast run before the cases: the first run after an install compiles the fast kernel
    (numba's on-disk cache, ~35 s) and solves the statics into the cache folder; no case should carry
    that. Reported apart."""
    fast = [s for s in solvers if s in ("fast", "fast_cosim")]
    if not fast:
        return {}
    t0 = time.perf_counter()
    r = run_case(replace(base, distance=5.0, analysis=replace(base.analysis, section=None),
                         solver=with_mode(base.solver, fast[0])))
    return {"wall_s": time.perf_counter() - t0, **({"kernel_load_s": r["kernel_load_s"]} if "error" not in r else {})}


def _cases(base: SimulationConfig, quick: bool) -> dict[str, SimulationConfig]:
    """The EN case, the 5/10/20-span lines (the same travel for every size: cost per simulated
    second, not per line length) and two pantographs 200 m apart."""
    cases = {"en50318_300kmh": base}
    for n in (5, 10, 20):
        cases[f"spans_{n}"] = replace(with_spans(base, n), distance=(100.0 if quick else 250.0))
    cases["two_pantographs"] = replace(
        base, distance=None, pantographs=(PantographPlacement("leading", base.pantographs[0].model, 210.0),
                                          PantographPlacement("trailing", base.pantographs[0].model, 10.0)))
    if quick:
        cases["en50318_300kmh"] = replace(base, distance=60.0)
        cases["two_pantographs"] = replace(cases["two_pantographs"], distance=60.0)
    return cases


def _jobs(base: SimulationConfig, cases: dict, solvers: tuple[str, ...], quick: bool) -> list[tuple]:
    """(solver, case name, config) for every solver and case; the fast solver also on the 3 km line
    (alone and with four pantographs 200 m apart); each solver's 3D EN study beside its planar one."""
    jobs = [(solver, name, replace(cfg, solver=with_mode(cfg.solver, solver)))
            for solver in solvers for name, cfg in cases.items()]
    if "fast" in solvers:
        jobs += [("fast", name, replace(cfg, solver=with_mode(cfg.solver, "fast"))) for name, cfg in _long_line(base, quick)]
    for solver, study in (("monolithic", "en50318-300kmh-3d"), ("fast", "en50318-300kmh-3d-fast")):
        if solver in solvers:
            c3 = load_simulation(KINDS["study"] / f"{study}.yaml")
            c3 = replace(c3, output=replace(c3.output, solution_file=False), distance=cases["en50318_300kmh"].distance)
            at = [j[:2] for j in jobs].index((solver, "en50318_300kmh")) + 1
            jobs.insert(at, (solver, "en50318_300kmh_3d", c3))
    return jobs


def _span_scaling(results: dict, solvers: tuple[str, ...], only) -> tuple[dict, dict]:
    """Per solver, the exponent of the dynamics' cost in the line length (5 to 20 spans) and the
    cost of each size relative to 5 spans."""
    ns = np.array([5, 10, 20], dtype=float)
    exponent, scaling = {}, {}
    for solver in solvers:
        if only and not all(f"spans_{n}" in only for n in (5, 10, 20)):
            continue
        cost = np.array([results[f"{solver}/spans_{n}"].get("rtf_dynamics", np.nan) for n in (5, 10, 20)])
        exponent[solver] = float(np.polyfit(np.log(ns), np.log(cost), 1)[0]) if np.all(np.isfinite(cost)) else float("nan")
        scaling[solver] = {n: float(c / cost[0]) for n, c in zip((5, 10, 20), cost)}
    return exponent, scaling


def benchmark(quick: bool = False, progress=None, solvers: tuple[str, ...] = DEFAULT_SOLVERS,
              only: tuple[str, ...] | None = None) -> dict:
    """All cases for each solver; ``quick`` shortens the runs (for a smoke test, not for the figures).
    With the monolithic solver, the EN 50318 case also runs in 3D (``en50318_300kmh_3d``, the same
    files with ``dimensions: 3``) beside the planar one. ``only``: run just these case names."""
    base = load_simulation(KINDS["study"] / "en50318-300kmh.yaml")
    base = replace(base, output=replace(base.output, solution_file=False))
    jobs = _jobs(base, _cases(base, quick), solvers, quick)
    if only:
        jobs = [j for j in jobs if j[1] in only]
    results: dict[str, dict] = {}
    warm_up = _warm_up(base, solvers)
    for i, (solver, name, cfg) in enumerate(jobs):
        key = f"{solver}/{name}"
        if progress:
            progress(i, len(jobs), key)
        results[key] = best_of(cfg, 1 if quick else CASE_REPEATS.get(solver, 1))
        results[key].update(solver=solver, spans=len(cfg.catenary.span_lengths), pantographs=len(cfg.pantographs))
    processes = {} if quick else _processes(solvers, progress, len(jobs))
    planar, three_d = results.get("monolithic/en50318_300kmh", {}), results.get("monolithic/en50318_300kmh_3d", {})
    # CPU time beside wall time: on a machine shared by more processes than cores the wall times measure
    # the scheduler; a case's CPU seconds (all its threads) measure its work
    cost_3d = {k: three_d[k] / planar[k] for k in ("wall_s", "dynamics_s", "cpu_s") if k in planar and k in three_d}
    exponent, scaling = _span_scaling(results, solvers, only)
    targets = target_figures(results, processes, quick, progress, solvers, extras=not only) \
        if {"fast", "fast_cosim"} & set(solvers) else {}
    return {
        "machine": {"cpu": platform.processor() or platform.machine(), "cores": mp.cpu_count(),
                    "python": platform.python_version(), "load_average_at_end": os.getloadavg()},
        "targets": targets,
        "warm_up": warm_up,
        "cases": results,
        "processes": processes,
        "cost_exponent_5_to_20_spans": exponent,
        "scaling_relative_to_5_spans": scaling,
        "cost_3d_over_planar": cost_3d,  # Exudyn ANCF, EN 50318 at 300 km/h, same line and pantograph
        "quick": quick,
    }


# the limits set for the multibody pantograph on the fast catenary against the monolithic run
MULTIBODY_LIMITS = {"mean_N": 0.01, "std_N": 0.03, "max_N": 0.05, "min_N": 0.05}
MULTIBODY_STUDIES = {"monolithic": "en50318-300kmh-multibody", "fast_cosim": "en50318-300kmh-multibody-fast"}


def multibody_figure(quick: bool = False) -> dict:
    """The multibody pantograph on the fast catenary against the monolithic ANCF run of the same
    pantograph (each in its own process): the EN statistics' relative differences and their limits."""
    runs = {}
    for mode, study in MULTIBODY_STUDIES.items():
        cfg = load_simulation(KINDS["study"] / f"{study}.yaml")
        cfg = replace(cfg, output=replace(cfg.output, solution_file=False))
        if quick:
            cfg = replace(cfg, distance=40.0, analysis=replace(cfg.analysis, section=(20.0, 50.0)))
        runs[mode] = run_case(cfg)
    out = {"runs": runs}
    a, b = runs["monolithic"].get("stats", {}), runs["fast_cosim"].get("stats", {})
    if a and b:
        out["rel_diff"] = {k: b[k] / a[k] - 1.0 for k in MULTIBODY_LIMITS}
        out["within_limits"] = all(abs(out["rel_diff"][k]) <= lim for k, lim in MULTIBODY_LIMITS.items())
        out["dynamics_speed_up"] = runs["monolithic"]["dynamics_s"] / runs["fast_cosim"]["dynamics_s"]
    return out


# the fully flexible pantograph against the rigid multibody one, same 3D line and files
FLEXIBLE_STUDIES = {"rigid": "en50318-300kmh-multibody-3d", "flexible": "en50318-300kmh-multibody-flexible-full-3d"}
FLEXIBLE_COST_LIMIT = 1.5


def flexible_figure(quick: bool = False, repeats: int = 2) -> dict:
    """The flexible pantograph's cost figure: the dynamics of the fully flexible pantograph's run against the rigid
    multibody run over the first 60 m of the EN line in 3D (10 m with ``quick``), each in its own
    process, alternately ``repeats`` times (a neighbour's load shifts in minutes): the best of each."""
    distance, section = (10.0, (12.0, 20.0)) if quick else (60.0, (20.0, 70.0))
    runs: dict[str, list[dict]] = {k: [] for k in FLEXIBLE_STUDIES}
    for _ in range(repeats):
        for kind, study in FLEXIBLE_STUDIES.items():
            cfg = load_simulation(KINDS["study"] / f"{study}.yaml")
            cfg = replace(cfg, output=replace(cfg.output, solution_file=False), distance=distance,
                          analysis=replace(cfg.analysis, section=section))
            runs[kind].append(run_case(cfg))
    best = {k: min((r.get("dynamics_s", np.inf) for r in rs), default=np.inf) for k, rs in runs.items()}
    cpu = {k: min((r.get("cpu_s", np.inf) for r in rs), default=np.inf) for k, rs in runs.items()}
    ratio = best["flexible"] / best["rigid"]
    return {"runs": runs, "distance_m": distance, "best_dynamics_s": best, "best_cpu_s": cpu,
            "dynamics_ratio": {"value": ratio, "target": FLEXIBLE_COST_LIMIT},
            "cpu_ratio": cpu["flexible"] / cpu["rigid"]}


def time_sweep(cases: int = 100, workers: int = 2, study: str = "en50318-300kmh-fast") -> dict:
    """``pantocat sweep`` of ``cases`` speeds (200-330 km/h) of a study on ``workers`` warm Dask
    workers, statistics only, timed from outside: cases per hour."""
    speeds = ", ".join(f"{v:.4f} km/h" for v in np.linspace(200.0, 330.0, cases))
    with tempfile.TemporaryDirectory(prefix="pantocat-bench-sweep-") as tmp:
        sweep = Path(tmp) / "sweep.yaml"
        sweep.write_text(f"name: bench sweep\nsimulation: {KINDS['study'] / (study + '.yaml')}\n"
                         f"sweep:\n  speed: [{speeds}]\n", encoding="utf-8")
        run = _timed([sys.executable, "-m", "pantocat", "sweep", str(sweep), "--workers", str(workers),
                      "--statistics-only", "--out", str(Path(tmp) / "out")])
    if "error" in run:
        return {"cases": cases, "workers": workers, **run}
    return {"cases": cases, "workers": workers, "study": study, **run, "cases_per_hour": 3600.0 * cases / run["wall_s"]}


def three_d_figures(results: dict, processes: dict) -> dict:
    """The fast solver in 3D against planar, each ratio of two numbers measured in this run: the
    whole process's CPU time (statistics only, the runs alternated), the 3D process's real-time
    factor, and the dynamics per step of the two cases."""
    out: dict = {}
    planar, spatial = (processes.get(f"fast/{s} --statistics-only", {}) for s in
                       (PROCESS_STUDIES["fast"], PROCESS_STUDIES_3D["fast"]))
    if "process_cpu_s" in planar and "process_cpu_s" in spatial:
        out["fast_3d_over_planar_process_cpu"] = {"value": spatial["process_cpu_s"] / planar["process_cpu_s"],
                                                  "target": 1.5}
        out["fast_3d_process_rtf_statistics_only"] = {"value": spatial["process_rtf"], "target": 0.6}
    a, b = results.get("fast/en50318_300kmh", {}), results.get("fast/en50318_300kmh_3d", {})
    if "dynamics_ms_per_step" in a and "dynamics_ms_per_step" in b:
        out["fast_3d_dynamics_ms_per_step"] = {"ms_3d": b["dynamics_ms_per_step"],
                                               "planar": a["dynamics_ms_per_step"],
                                               "ratio": b["dynamics_ms_per_step"] / a["dynamics_ms_per_step"]}
    return out


def target_figures(results: dict, processes: dict, quick: bool, progress=None,
                  solvers: tuple[str, ...] = ("fast", "fast_cosim"), extras: bool = True) -> dict:
    """The fast solvers' figures against their targets from this run's cases, processes and (``extras``) two more measurements:
    the multibody pantograph (with fast_cosim), the sweep (with fast); each ratio is formed from
    numbers measured in this run."""
    out: dict = {}
    fast = results.get("fast/en50318_300kmh", {})
    if "dynamics_ms_per_step" in fast:
        out["fast_dynamics_ms_per_step"] = {"value": fast["dynamics_ms_per_step"], "target": 0.10}
    for key, target in (("fast/en50318-300kmh-fast", 0.40), ("fast/en50318-300kmh-fast --statistics-only", 0.40),
                        ("fast_cosim/en50318-300kmh-multibody-fast", 1.0),
                        ("fast_cosim/en50318-300kmh-multibody-fast --statistics-only", 1.0)):
        if "process_rtf" in processes.get(key, {}):
            out[f"process_rtf {key}"] = {"value": processes[key]["process_rtf"], "target": target}
    out.update(three_d_figures(results, processes))
    ns = [n for n in SPANS_FAST if f"fast/spans_{n}" in results and "rtf_dynamics" in results[f"fast/spans_{n}"]]
    if len(ns) >= 2:
        cost = [results[f"fast/spans_{n}"]["rtf_dynamics"] for n in ns]
        out["fast_cost_exponent"] = {"spans": ns, "value": float(np.polyfit(np.log(ns), np.log(cost), 1)[0]),
                                     "target": 1.1}
    four = results.get("fast/spans_50_four_pantographs", {})
    if "peak_memory_MiB" in four:
        out["fast_peak_memory_50_spans_4_pantographs_MiB"] = {"value": four["peak_memory_MiB"], "target": 2048}
    if extras and "fast_cosim" in solvers:
        if progress:
            progress(0, 1, "multibody pantograph, fast catenary vs monolithic")
        out["multibody"] = multibody_figure(quick)
    single = processes.get("fast/en50318-300kmh-fast --statistics-only", {})
    if extras and not quick and "process_wall_s" in single:
        if progress:
            progress(0, 1, "100-case sweep on 2 workers")
        out["sweep"] = sweep = time_sweep()
        if "cases_per_hour" in sweep:
            per_process = 3600.0 / single["process_wall_s"]
            out["sweep_vs_one_process_per_case"] = {"value": sweep["cases_per_hour"] / per_process, "target": 3.0,
                                                    "one_process_per_case_cases_per_hour": per_process}
    return out
