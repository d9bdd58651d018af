"""Side-by-side measurements of docs/performance.md, "Speed for every study": the fast solver's
compiled step; the pieces of one compiled step (CPU time, each repeated inside numba); the
multibody pantograph on the fast catenary against the monolithic ANCF run; the fast solver's cost
from 5 to 50 spans and its memory with four pantographs (each case in its own process). Prints one
JSON line per result.

    python docs/scripts/speed_measurements.py [step] [profile] [multibody] [scaling] [kernel_scaling] [--quick]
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
from pantocat.solver.fast import banded, case, elements, records
from pantocat.solver.fast import step as fk
from pantocat.solver.fast.catenary import cached_linear_line
from pantocat.solver.fast.model import LinearModel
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
        r = case.run(cfg, RunScaffold(cfg), static)
        show(f"step_ms_compiled_{rep}", 1e3 * r.wall_time["dynamics"] / r.steps)


@njit
def _repeat(n, which, k, c, b, t):
    """Piece ``which`` of the step, n times (the state is the run's at its end)."""
    band, s = k.band, k.state
    for _ in range(n):
        if which == 0:
            elements.place(t, k.strips, k.wire, k.contacts, band.rows, band.inv2)
        elif which == 1:
            fk.predict_vectors(k.params, s, k.f0, c[0])
            banded.products(band, s.qp, s.vp, c[0])
        elif which == 2:
            banded.products(band, s.qp, s.vp, c[3])
        elif which == 3:
            banded.band_solve(band.rows, band.inv2, b)
        elif which == 4:
            b[:] = 0.0
            b[2000] = 1.0
            banded.column_solve(band.rows, band.inv2, b, 2000, 2000)
        elif which == 5:
            s.acc[:] = c[2]
            fk.newton(k, c[0])


def _case(cfg):
    """The model, its strips and the kernel of a case at its start state."""
    model = LinearModel(cfg, cached_linear_line(cfg))
    strips = [case.StripOnWire(idx[0], ref, pl.start + s.x_offset) for pl, idx, ref in model.pantographs
              for s in pl.model.strips]
    return model, strips, case.prepared_kernel(cfg, model, strips)[1]


def profile(quick: bool) -> None:
    """CPU microseconds of each piece of one compiled step on the EN line, and the whole step."""
    cfg = load_simulation(resolve("en50318-300kmh-fast", "study"))
    cfg = shorten(cfg) if quick else cfg
    model, strips, k = _case(cfg)
    steps = int(round(cfg.duration / cfg.solver.time_step))
    rec = records.records(steps, len(strips), len(k.uplift_dofs))
    c0 = time.process_time()
    solves = fk.run_steps(1, steps, k, rec)[2]
    whole = (time.process_time() - c0) / steps  # includes loading the cached kernel
    k2 = _case(cfg)[2]
    c0 = time.process_time()
    fk.run_steps(1, steps, k2, rec)
    whole = min(whole, (time.process_time() - c0) / steps)
    c = (np.zeros(model.size), k.f0, k.state.acc.copy(), np.zeros(model.size))
    out = {"coordinates": model.size, "half_bandwidth": int(k.band.rows.shape[1] - 1),
           "back_substitutions_per_step": solves / steps,
           "whole_step_us_cpu": 1e6 * whole}
    n = 200 if quick else 3000
    for which, name in enumerate(("place", "predict_with_products", "band_products", "band_solve",
                                  "column_solve", "newton")):
        b = np.random.default_rng(0).random(model.size)
        _repeat(1, which, k, c, b, steps * cfg.solver.time_step)
        c0 = time.process_time()
        _repeat(n, which, k, c, b, steps * cfg.solver.time_step)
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


def _alone(cfg) -> tuple[float, float]:
    """CPU and wall seconds of a case's steps in the compiled kernel (no build, no Python per step)."""
    model, strips, k = _case(cfg)
    steps = int(round(cfg.duration / cfg.solver.time_step))
    rec = records.records(steps, len(strips), len(k.uplift_dofs))
    fk.run_steps(1, 0, k, rec)
    c0, t0 = time.process_time(), time.perf_counter()
    status = fk.run_steps(1, steps, k, rec)[0]
    assert status == fk.OK
    return time.process_time() - c0, time.perf_counter() - t0


def kernel_scaling(quick: bool) -> None:
    """The compiled step alone (``run_steps`` over the whole run, no build, no Python per step) at
    5 / 10 / 20 / 50 spans (250 m of travel) and on the EN line: best of 3, CPU and wall per step,
    and the exponent 5 -> 50 spans of each."""
    import os

    base = load_simulation(resolve("en50318-300kmh-fast", "study"))
    spans, travel = ((5, 10), 30.0) if quick else ((5, 10, 20, 50), 250.0)
    out = {"load_average": os.getloadavg()[0]}
    for name, cfg in [(f"spans_{n}", replace(with_spans(base, n), distance=travel)) for n in spans] + [("en50318", base)]:
        runs = [_alone(cfg) for _ in range(3)]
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
        {"step": step, "profile": profile, "multibody": multibody, "scaling": scaling,
         "kernel_scaling": kernel_scaling}[name](quick)
