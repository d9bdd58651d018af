"""Figures of the 3D model for docs/validation.md: the EN 50318 case at 300 km/h planar, in 3D with
zero stagger and in 3D with the model's stagger; the EN 50318 table of the 3D run; the lateral
contact position at the supports. Writes docs/img/three-d-measurements.json and the 3D run's
lateral.png / strip_use.png.

    python docs/scripts/three_d_measurements.py docs/img
"""
import json
import shutil
import sys
import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np

from pantocat.config.catenary import LateralLayout
from pantocat.config.registry import resolve
from pantocat.config.simulation import load_simulation
from pantocat.post.output import write_json
from pantocat.post.summary import summarize, write_run_outputs
from pantocat.solver.registry import simulate
from pantocat.studies.validation import check, load_validation


def zero_stagger(cfg):
    z = (0.0,) * len(cfg.catenary.support_x)
    return replace(cfg, catenary=replace(cfg.catenary, lateral=LateralLayout(z, z, True)))


def lateral_at_supports(result, cfg) -> list[dict]:
    x = result.positions[cfg.pantographs[0].name]
    out = []
    for xs, z in zip(cfg.catenary.support_x, cfg.catenary.lateral.contact_wire):
        if x[0] <= xs <= x[-1]:
            i = int(np.argmin(np.abs(x - xs)))
            out.append({"x_m": xs, "stagger_m": z, "contact_m": float(result.strips[0].lateral[i]),
                        "error_mm": float((result.strips[0].lateral[i] - z) * 1e3)})
    return out


def main(img: str) -> None:
    quiet = lambda c: replace(c, output=replace(c.output, solution_file=False))  # noqa: E731
    c2 = quiet(load_simulation(resolve("en50318-300kmh", "study")))
    c3 = quiet(load_simulation(resolve("en50318-300kmh-3d", "study")))
    runs = {"planar": simulate(c2), "3d_zero_stagger": simulate(zero_stagger(c3)),
            "3d": simulate(c3)}
    summaries = {k: summarize(r) for k, r in runs.items()}
    ranges = next(c.ranges for c in load_validation(resolve("validation-en50318", "study")).cases
                  if c.simulation.speed == c2.speed)
    data = {"wall_s": {k: float(sum(r.wall_time.values())) for k, r in runs.items()},
            "dynamics_s": {k: float(r.wall_time["dynamics"]) for k, r in runs.items()}}
    for k, s in summaries.items():
        data[k] = {**s["pantographs"][0]["stats"], "uplift_max_mm": s["uplift_max_mm"]}
    p = data["planar"]
    for k in ("3d_zero_stagger", "3d"):
        d = data[k]
        data[f"{k}_vs_planar"] = {"mean_pct": 100 * (d["mean_N"] / p["mean_N"] - 1),
                                  "std_pct": 100 * (d["std_N"] / p["std_N"] - 1),
                                  "uplift_mm": d["uplift_max_mm"] - p["uplift_max_mm"]}
    data["en50318_table_3d"] = check(summaries["3d"], ranges)
    data["lateral_at_supports_3d"] = lateral_at_supports(runs["3d"], c3)
    lat = dict(summaries["3d"]["pantographs"][0]["lateral"])
    lat.pop("strip_use")
    data["lateral_3d"] = lat
    out = Path(img)
    write_json(out / "three-d-measurements.json", data)
    with tempfile.TemporaryDirectory() as tmp:
        write_run_outputs(runs["3d"], Path(tmp), summaries["3d"])
        for f in ("lateral.png", "strip_use.png"):
            shutil.copy(Path(tmp) / f, out / f"three-d-300kmh-{f}")
    print(json.dumps({k: v for k, v in data.items() if k != "en50318_table_3d"}, indent=1, default=float))
    for q in data["en50318_table_3d"]:
        print(f"| {q['name']} | {q['value']:.2f} {q['unit']} | {q['range'][0]:g} – {q['range'][1]:g} {q['unit']} | "
              f"{'yes' if q['pass'] else '**no**'} |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "docs/img")
