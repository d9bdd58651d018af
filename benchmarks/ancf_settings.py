"""The ANCF run's speed settings side by side: the EN 50318 300 km/h case over a stretch with the
settings before (full Gauss rule, Newton tolerance 1e-5) and the defaults, each in its own process,
alternately (a shared machine's load moves in minutes), with Exudyn's timer shares; ratios, not
absolute times, are the figures.

    python benchmarks/ancf_settings.py [--distance 100] [--repeats 2] [--dimensions 2] [--json out.json]
"""
from __future__ import annotations

import argparse
import json
import os
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from pantocat.config.registry import KINDS  # noqa: E402
from pantocat.config.simulation import load_simulation  # noqa: E402
from pantocat.studies.benchmark import run_case  # noqa: E402

SETTINGS = {"before": {"newton_tolerance": 1e-5, "reduced_integration": False},
            "reduced": {"newton_tolerance": 1e-5, "reduced_integration": True},
            "default": {}}


def case(distance: float, dimensions: int, settings: dict):
    study = "en50318-300kmh.yaml" if dimensions == 2 else "en50318-300kmh-3d.yaml"
    cfg = load_simulation(KINDS["study"] / study)
    solver = replace(cfg.solver, **settings) if settings else cfg.solver
    section = (max(0.0, distance - 60.0), distance)
    return replace(cfg, distance=distance, solver=solver, output=replace(cfg.output, solution_file=False),
                   analysis=replace(cfg.analysis, section=section))


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--distance", type=float, default=100.0)
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--dimensions", type=int, default=2)
    ap.add_argument("--only", nargs="*", default=list(SETTINGS))
    ap.add_argument("--json", type=Path)
    a = ap.parse_args()
    runs: dict[str, list[dict]] = {k: [] for k in a.only}
    for _ in range(a.repeats):
        for name in a.only:
            r = run_case(case(a.distance, a.dimensions, SETTINGS[name]))
            runs[name].append(r)
            sh = r.get("exudyn_timer_shares", {})
            print(f"{name:8s} dynamics {r.get('dynamics_s', np.nan):7.1f} s  Newton/step {r.get('newton_per_step', 0):.2f}"
                  f"  sigma {r.get('stats', {}).get('std_N', np.nan):.4f} N  mean {r.get('stats', {}).get('mean_N', np.nan):.4f} N"
                  f"  ODE2RHS {100 * sh.get('ode2_rhs', np.nan):.0f} %  load {r.get('load_average', np.nan):.1f}", flush=True)
    best = {k: min(r["dynamics_s"] for r in rs) for k, rs in runs.items()}
    base = best.get("before")
    for k, v in best.items():
        print(f"best {k:8s} {v:7.1f} s" + (f"  {base / v:.2f}x faster than before" if base else ""))
    if a.json:
        a.json.write_text(json.dumps({"runs": runs, "best_dynamics_s": best, "load": os.getloadavg()}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
