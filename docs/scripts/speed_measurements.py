"""Side-by-side measurements of docs/performance.md, "Speed for every study": the compiled and the
numpy step of the fast solver in one process; the multibody pantograph on the fast catenary against
the monolithic ANCF run; the fast solver's cost from 5 to 50 spans and its memory with four
pantographs (each case in its own process). Prints one JSON line per result.

    python docs/scripts/speed_measurements.py [step] [multibody] [scaling]   [--quick: short stretches]
"""
import json
import sys
from dataclasses import replace

import numpy as np

from pantocat.catenary.static_cache import cached_static_equilibrium
from pantocat.config.registry import resolve
from pantocat.config.simulation import PantographPlacement, load_simulation
from pantocat.post.compare import statistics_table
from pantocat.solver import fast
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
    chosen = [a for a in sys.argv[1:] if not a.startswith("--")] or ["step", "multibody", "scaling"]
    for name in chosen:
        {"step": step, "multibody": multibody, "scaling": scaling}[name](quick)
