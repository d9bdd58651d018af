"""The monolithic ANCF run on 1 and on N threads, each in its own process, alternately: the
statistics must agree (Exudyn's threads sum the same terms in another order), and the CPU and wall
times side by side (on a shared machine the wall-time ratio measures the load as much as the
threads: quote the load with it).

    python benchmarks/ancf_threads.py [--distance 4] [--threads 2] [--repeats 1] [--study en50318-300kmh.yaml]
"""
from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from pantocat.config.registry import KINDS  # noqa: E402
from pantocat.config.simulation import load_simulation  # noqa: E402
from pantocat.studies.benchmark import run_case  # noqa: E402


def case(study: str, distance: float, threads: int):
    cfg = load_simulation(KINDS["study"] / study)
    section = (max(0.0, distance - 60.0), distance)
    return replace(cfg, distance=distance, solver=replace(cfg.solver, threads=threads),
                   output=replace(cfg.output, solution_file=False), analysis=replace(cfg.analysis, section=section))


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--study", default="en50318-300kmh.yaml")
    ap.add_argument("--distance", type=float, default=4.0)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=1)
    a = ap.parse_args()
    runs = []
    for _ in range(a.repeats):
        for n in (1, a.threads):
            r = run_case(case(a.study, a.distance, n))  # its own process: CPU of all its threads
            if "error" in r:
                print(f"threads {n}: {r['error']}")
                return 1
            st = {"mean_force_N": r["mean_force_N"], **r["stats"]}  # stats: {} on a stretch without a section
            runs.append({**r, "threads": n, "stats": st})
            print(f"threads {n}: " + "  ".join(f"{k} {v:.12g}" for k, v in st.items() if isinstance(v, float)) +
                  f"  Newton/step {r['newton_per_step']:.3f}  "
                  f"dynamics {r['dynamics_s']:.1f} s  case wall {r['wall_s']:.1f} s  CPU {r['cpu_s']:.1f} s  "
                  f"load {r['load_average']:.1f}", flush=True)
    one_t = [r for r in runs if r["threads"] == 1]
    many = [r for r in runs if r["threads"] != 1]
    worst = max(abs(m["stats"][k] - o["stats"][k]) / max(abs(o["stats"][k]), 1e-300)
                for o, m in zip(one_t, many) for k in o["stats"] if isinstance(o["stats"][k], float))
    print(f"largest relative difference of any statistic, 1 vs {a.threads} threads: {worst:.3g}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
