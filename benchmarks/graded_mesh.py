"""The graded mesh against the uniform one: the EN 50318 case (300 km/h unless --study), whole
run, each mesh in its own process, alternately (a shared machine's load moves in minutes); per
case the elements per wire, CPU seconds of the case's process (statics, build and dynamics: the
figure on a shared machine), dynamics wall time, Newton iterations per step and the EN 50317
statistics, with each statistic's change against the uniform mesh.

    python benchmarks/graded_mesh.py [--study en50318-300kmh.yaml] [--repeats 1]
        [--case uniform:-:- --case 2m-60m:2:60 ...]   (name:coarse element m:fine margin m; '-': uniform)
"""
from __future__ import annotations

import argparse
import json
import sys
from dataclasses import replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from pantocat.catenary.geometry import line_geometry  # noqa: E402
from pantocat.config.registry import KINDS  # noqa: E402
from pantocat.config.simulation import load_simulation  # noqa: E402
from pantocat.studies.benchmark import run_case  # noqa: E402

CASES = ("uniform:-:-", "2m-60m:2:60", "4m-60m:4:60", "2m-30m:2:30")


def case(study: str, spec: str):
    _, coarse, margin = spec.split(":")
    cfg = load_simulation(KINDS["study"] / study)
    if coarse == "-":  # main's mesh: the file's element length everywhere
        solver = replace(cfg.solver, graded_mesh=False)
    else:
        solver = replace(cfg.solver, graded_mesh=True, coarse_element_length=float(coarse),
                         fine_margin=cfg.solver.fine_margin if margin == "-" else float(margin))
    return replace(cfg, solver=solver, output=replace(cfg.output, solution_file=False))


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--study", default="en50318-300kmh.yaml")
    ap.add_argument("--case", action="append", dest="cases")
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--json", type=Path)
    a = ap.parse_args()
    specs = a.cases or list(CASES)
    runs: list[dict] = []
    for _ in range(a.repeats):
        for spec in specs:
            cfg = case(a.study, spec)
            elements = len(line_geometry(cfg.meshed_catenary(), cfg.solver.element_length).element_lengths)
            r = run_case(cfg)
            if "error" in r:
                print(f"{spec}: {r['error']}", flush=True)
                continue
            runs.append({"case": spec, "elements_per_wire": elements, **r})
            base = next((x for x in runs if x["case"] == specs[0]), None)
            st = r["stats"]
            diff = {k: 100 * (st[k] / base["stats"][k] - 1) for k in st
                    if base and isinstance(st[k], float) and base["stats"].get(k)}
            print(f"{spec:14s} elements/wire {elements:5d}  CPU {r['cpu_s']:6.1f} s  dynamics {r['dynamics_s']:6.1f} s"
                  f"  Newton/step {r['newton_per_step']:.2f}  load {r['load_average']:.1f}", flush=True)
            print("    " + "  ".join(f"{k} {v:.4f}" + (f" ({diff[k]:+.2f} %)" if k in diff else "")
                                     for k, v in st.items() if isinstance(v, float)), flush=True)
    if a.json:
        a.json.write_text(json.dumps(runs, indent=1, default=str))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
