"""The cost of the 3D co-simulation of the fully flexible pantograph against its monolithic 3D run,
side by side in one process, alternately (monolithic, cosim, monolithic, cosim), over a short
stretch of the EN 50318 line at 300 km/h (studies/en50318-300kmh-multibody-flexible-full-3d.yaml).
The reduced models and the static state are built by a first, untimed run.

    PYTHONPATH=. python benchmarks/cosim_flexible_cost.py [--distance 2] [--study STUDY.yaml]

Prints the dynamics wall time (the stepping, without static state and build) of each run, their
ratio, and the statistics of both over the stretch (mean, sigma, max, min of the raw total force)."""
import argparse
import json
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from pantocat.config.simulation import load_simulation, with_mode
from pantocat.solver.registry import simulate

ROOT = Path(__file__).resolve().parent.parent


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--distance", type=float, default=2.0, help="m travelled per run (default 2)")
    p.add_argument("--study", default=str(ROOT / "studies" / "en50318-300kmh-multibody-flexible-full-3d.yaml"))
    p.add_argument("--repeat", type=int, default=2)
    args = p.parse_args()
    base = replace(load_simulation(args.study), distance=args.distance)
    cfgs = {m: replace(base, solver=with_mode(base.solver, m)) for m in ("monolithic", "cosim")}
    t0 = time.perf_counter()
    simulate(replace(cfgs["monolithic"], distance=0.1))   # reduced models, static state: untimed
    print(f"warm-up (reduced models, static state, 0.1 m): {time.perf_counter() - t0:.1f} s", flush=True)
    walls: dict[str, list[float]] = {m: [] for m in cfgs}
    last = {}
    for _ in range(args.repeat):
        for mode, cfg in cfgs.items():
            r = simulate(cfg)
            walls[mode].append(r.wall_time["dynamics"])
            last[mode] = r
            print(f"{mode}: dynamics {r.wall_time['dynamics']:.2f} s, build {r.wall_time['build']:.2f} s, "
                  f"{r.steps} steps", flush=True)
    name = base.pantographs[0].name
    out = {"study": args.study, "distance_m": args.distance, "dynamics_s": walls,
           "ratio_cosim_over_monolithic": [c / m for c, m in zip(walls["cosim"], walls["monolithic"])]}
    for mode, r in last.items():
        f = r.total_force(name)
        out[mode] = {"mean_N": float(np.mean(f)), "std_N": float(np.std(f)), "max_N": float(np.max(f)),
                     "min_N": float(np.min(f)), "info": {k: v for k, v in r.info.items() if isinstance(v, (int, float, str))}}
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
