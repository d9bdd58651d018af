"""Side-by-side measurements of docs/performance.md, "Speed for every study": the compiled and the
numpy step of the fast solver in one process; cases stepped together (``fast_batch``: per-case
step cost for k = 1, 2, 4, 8 cases of different speeds, CPU and wall, alternating); the pieces of one compiled step (CPU time, each
repeated inside numba); the multibody pantograph on the fast catenary against the monolithic ANCF
run; the fast solver's cost from 5 to 50 spans and its memory with four pantographs (each case in
its own process). Prints one JSON line per result.

    python docs/scripts/speed_measurements.py [step] [profile] [multibody] [scaling] [kernel_scaling] [batch]
        [--spans N] [--quick]
"""
import json
import sys
import time
from dataclasses import replace

import numpy as np
from numba import njit

from pantocat.catenary.static_cache import cached_static_equilibrium
from pantocat.config.registry import resolve
from pantocat.config.simulation import PantographPlacement, load_simulation
from pantocat.post.compare import statistics_table
from pantocat.solver import fast
from pantocat.solver import fast_kernel as fk
from pantocat.solver.registry import simulate
from pantocat.solver.scaffold import RunScaffold
from pantocat.studies.benchmark import run_case, with_spans
from _quick import quick_requested, shorten


def show(name, value) -> None:
    print(json.dumps({name: value}, default=float), flush=True)


def step(quick: bool) -> None:
    cfg = load_simulation(resolve("en50318-300kmh-fast", "study"))
    cfg = shorten(cfg) if quick else cfg
    static = cached_static_equilibrium(cfg.catenary, cfg.solver.element_length, n_probes=1)
    for rep in range(2):
        for kernel in ("compiled", "numpy"):
            r = fast.run(cfg, RunScaffold(cfg), static, kernel=kernel)
            show(f"step_ms_{kernel}_{rep}", 1e3 * r.wall_time["dynamics"] / r.steps)


@njit
def _repeat(n, which, k, c, b, t):
    """Piece ``which`` of the step, n times (the state is the run's at its end)."""
    p, vec, band, ct, cw, cs, dr, ds, st, work = k
    for _ in range(n):
        if which == 0:
            fk.place(t, ct, cw, cs, band[0], band[1])
        elif which == 1:
            fk.predict(p, vec, band, c[1], c[0])
        elif which == 2:
            fk.products(band, vec[7], vec[8], c[3])
        elif which == 3:
            fk.band_solve(band[0], band[1], b)
        elif which == 4:
            b[:] = 0.0
            b[2000] = 1.0
            fk.column_solve(band[0], band[1], b, 2000, 2000)
        elif which == 5:
            vec[3][:] = c[2]
            fk.newton(p, vec, band, c[0], ct, cs, dr, ds, st, work)


def profile(quick: bool) -> None:
    """CPU microseconds of each piece of one compiled step on the EN line, and the whole step."""
    cfg = load_simulation(resolve("en50318-300kmh-fast", "study"))
    cfg = shorten(cfg) if quick else cfg
    cat = fast.cached_fast_catenary(cfg)
    model = fast.LinearModel(cfg, cat)
    contacts = [fast.Contact(model, cfg.contact, idx[0], ref, pl.start + s.x_offset, cfg.speed)
                for pl, idx, ref in model.pantographs for s in pl.model.strips]
    integ = fast.Integrator(cfg, model, contacts)
    integ.start()
    k = fast.KernelData(integ, model, contacts)
    steps = int(round(cfg.duration / cfg.solver.time_step))
    rec = tuple(np.empty((steps, n)) for n in (len(contacts), len(contacts), len(k.up_dofs)))
    c0 = time.process_time()
    solves = fk.run_steps(1, steps, k.p, k.vec, k.band, k.f0, k.ct, k.cw, k.cs, k.dr, k.ds, k.st, k.up_dofs,
                          k.work, rec)[2]
    whole = (time.process_time() - c0) / steps  # includes loading the cached kernel
    c0 = time.process_time()
    k2 = fast.KernelData(integ, model, contacts)
    fk.run_steps(1, steps, k2.p, k2.vec, k2.band, k2.f0, k2.ct, k2.cw, k2.cs, k2.dr, k2.ds, k2.st, k2.up_dofs,
                 k2.work, rec)
    whole = min(whole, (time.process_time() - c0) / steps)
    args = (k.p, k.vec, k.band, k.ct, k.cw, k.cs, k.dr, k.ds, k.st, k.work)
    c = (np.zeros(model.size), k.f0, k.vec[3].copy(), np.zeros(model.size))
    fk.predict(k.p, k.vec, k.band, k.f0, c[0])
    out = {"coordinates": model.size, "half_bandwidth": int(k.band[0].shape[1] - 1),
           "back_substitutions_per_step": solves / steps,
           "whole_step_us_cpu": 1e6 * whole}
    n = 200 if quick else 3000
    for which, name in enumerate(("place", "predict_with_products", "band_products", "band_solve",
                                  "column_solve", "newton")):
        b = np.random.default_rng(0).random(model.size)
        _repeat(1, which, args, c, b, steps * cfg.solver.time_step)
        c0 = time.process_time()
        _repeat(n, which, args, c, b, steps * cfg.solver.time_step)
        out[f"{name}_us_cpu"] = 1e6 * (time.process_time() - c0) / n
    show("step_profile", out)


def multibody(quick: bool) -> None:
    ancf = load_simulation(resolve("en50318-300kmh-multibody", "study"))
    on_fast = load_simulation(resolve("en50318-300kmh-multibody-fast", "study"))
    if quick:
        ancf, on_fast = shorten(ancf), shorten(on_fast)
    a = simulate(replace(ancf, output=replace(ancf.output, solution_file=False)))
    b = simulate(on_fast)
    show("multibody_fast_vs_ancf", {row["quantity"]: row for row in statistics_table(b, a)})
    show("multibody_dynamics_s", {"monolithic": a.wall_time["dynamics"], "fast_cosim": b.wall_time["dynamics"],
                                  "fast_cosim_mb_side": b.info["mb_wall_time_s"]})


def _kernels(cfgs):
    from pantocat.solver import fast_batch

    setups = [fast.prepare_case(c, RunScaffold(c), None) for c in cfgs]
    return setups, [fast.KernelData(su.integrator, su.model, su.contacts) for su in setups], fast_batch


def _alone(cfgs) -> tuple[float, float]:
    """CPU and wall seconds of every case's steps, one case after the other (fast.run's kernel)."""
    setups, kernels, _ = _kernels(cfgs)
    cpu = wall = 0.0
    for su, k in zip(setups, kernels):
        rec = tuple(np.empty((su.steps, n)) for n in (len(su.contacts), len(su.contacts), len(k.up_dofs)))
        args = (k.p, k.vec, k.band, k.f0, k.ct, k.cw, k.cs, k.dr, k.ds, k.st, k.up_dofs, k.work, rec)
        fk.run_steps(1, 0, *args)
        c0, t0 = time.process_time(), time.perf_counter()
        status = fk.run_steps(1, su.steps, *args)[0]
        cpu, wall = cpu + time.process_time() - c0, wall + time.perf_counter() - t0
        assert status == fk.OK
    return cpu, wall


def _together(cfgs) -> tuple[float, float]:
    """CPU and wall seconds of the same steps with all the cases stepped together."""
    setups, kernels, fb = _kernels(cfgs)
    shared, List = fb.shared_arrays(kernels)
    cases = List()
    for su, k in zip(setups, kernels):
        rec = tuple(np.empty((su.steps, n)) for n in (len(su.contacts), len(su.contacts), len(k.up_dofs)))
        cases.append((k.p, k.vec, k.f0, k.ct, k.cw, k.cs, k.dr, k.ds, k.st, k.up_dofs, k.work, rec))
    last = np.array([su.steps for su in setups], dtype=np.int64)
    status, done, solves = (np.zeros(len(cfgs), np.int64) for _ in range(3))
    fk.run_batch_steps(1, 0, kernels[0].band, cases, last, status, done, solves, shared)
    c0, t0 = time.process_time(), time.perf_counter()
    fk.run_batch_steps(1, int(last.max()), kernels[0].band, cases, last, status, done, solves, shared)
    assert np.all(status == fk.OK) and np.all(done == last)
    return time.process_time() - c0, time.perf_counter() - t0


def batch(quick: bool) -> None:
    """Per-case cost of a step with k = 1, 2, 4, 8 cases (speeds 250-320 km/h) stepped together
    against the same cases one after the other, inside numba (no build, no Python per step),
    alternately, best of 3, CPU and wall."""
    import os

    base = load_simulation(resolve("en50318-300kmh-fast", "study"))
    spans = int(sys.argv[sys.argv.index("--spans") + 1]) if "--spans" in sys.argv else 0
    if spans:
        base = replace(with_spans(base, spans), distance=250.0)
    base = shorten(base) if quick else base
    for k in (1, 2, 4, 8):
        cfgs = [replace(base, speed=v / 3.6, distance=base.travel()) for v in np.linspace(250.0, 320.0, k)]
        steps = sum(int(round(c.duration / c.solver.time_step)) for c in cfgs)
        best = {}
        for _ in range(3):
            for name, fn in (("alone", _alone), ("together", _together)):
                cpu, wall = fn(cfgs)
                best[name + "_cpu"] = min(best.get(name + "_cpu", 1e9), cpu)
                best[name + "_wall"] = min(best.get(name + "_wall", 1e9), wall)
        show(f"batch_{k}", {"cases": k, "steps": steps, "coordinates": fast.LinearModel(base, fast.cached_fast_catenary(base)).size,
                            **{f"{n}_us_per_case_step": 1e6 * v / steps for n, v in best.items()},
                            "load_average": os.getloadavg()[0]})


def kernel_scaling(quick: bool) -> None:
    """The compiled step alone (``run_steps`` over the whole run, no build, no Python per step) at
    5 / 10 / 20 / 50 spans (250 m of travel) and on the EN line: best of 3, CPU and wall per step,
    and the exponent 5 -> 50 spans of each."""
    import os

    base = load_simulation(resolve("en50318-300kmh-fast", "study"))
    spans, travel = ((5, 10), 30.0) if quick else ((5, 10, 20, 50), 250.0)
    out = {"load_average": os.getloadavg()[0]}
    for name, cfg in [(f"spans_{n}", replace(with_spans(base, n), distance=travel)) for n in spans] + [("en50318", base)]:
        runs = [_alone([cfg]) for _ in range(3)]
        steps = int(round(cfg.duration / cfg.solver.time_step))
        out[name] = {"cpu_us": 1e6 * min(c for c, _ in runs) / steps, "wall_us": 1e6 * min(w for _, w in runs) / steps}
    for kind in ("cpu_us", "wall_us"):
        cost = [out[f"spans_{n}"][kind] for n in spans]
        out[f"exponent_{kind}"] = float(np.polyfit(np.log(spans), np.log(cost), 1)[0])
    show("kernel_scaling", out)


def scaling(quick: bool) -> None:
    base = load_simulation(resolve("en50318-300kmh-fast", "study"))
    spans = (5, 10) if quick else (5, 10, 20, 50)
    travel = 30.0 if quick else 250.0
    cost = []
    for n in spans:
        r = run_case(replace(with_spans(base, n), distance=travel))
        show(f"spans_{n}", r)
        cost.append(r["rtf_dynamics"])
    show("cost_exponent", float(np.polyfit(np.log(spans), np.log(cost), 1)[0]))
    m, line = base.pantographs[0].model, with_spans(base, spans[-1])
    gap = min(200.0, (line.catenary.length - travel - 20.0) / 3)  # 200 m apart where the line allows
    four = tuple(PantographPlacement(f"p{i}", m, 10.0 + gap * i) for i in range(4))
    show(f"spans_{spans[-1]}_four_pantographs", run_case(replace(line, distance=travel, pantographs=four)))


if __name__ == "__main__":
    quick = quick_requested()
    chosen = [a for a in sys.argv[1:] if not a.startswith("--") and not a.isdigit()] or ["step", "profile", "multibody", "scaling"]
    for name in chosen:
        {"step": step, "profile": profile, "multibody": multibody, "scaling": scaling, "batch": batch,
         "kernel_scaling": kernel_scaling}[name](quick)
