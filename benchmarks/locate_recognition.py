"""Recognition figure of ``pantocat locate``: records made with one random defect each (type,
position, size drawn from the shipped ranges, ``studies/locate.py::SIZES``), 5 % noise on the force
(Gaussian, σ = 5 % of the mean force, every sample) and a speed error uniform in ±2 %; each searched
on the healthy line at the nominal speed; the share whose position is found within one dropper
interval and whose type is found, and each search's wall time.

    python benchmarks/locate_recognition.py [--records 20] [--seed 1] [--workers 2] [--out DIR]
        [--line en50318-2002] [--pantograph en50318-2mass] [--speed '300 km/h'] [--section LO HI]

    python benchmarks/locate_recognition.py --example studies/locate/en50318-300kmh-record.csv --seed 11

makes the shipped recognition example instead (record 0 of that seed, cut to the analysis section
± 10 m, every third sample) and prints its defect, which the file does not hold.

The defect positions are drawn in the analysis section less 10 m at either end (the search looks
at the record in the analysis section). A dropper too long by more than its stretch under load
hangs slack: that line is a broken dropper's, so ``dropper_missing`` found for it counts as the
type found (the strict count is printed too). The static states of the candidates are cached in
``$PANTOCAT_CACHE`` and shared by the searches (the first search's time is the cold one).
"""
from __future__ import annotations

import argparse
import json
import os
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from pantocat.config.registry import resolve
from pantocat.studies.locate import (base_simulation, defect_position, draw_defect, dropper_interval, locate,
                                     make_record)


def type_found(true: str, error: float, found: str) -> tuple[bool, bool]:
    """(strict, counting a slack too-long dropper as a broken one)."""
    strict = true == found
    return strict, strict or (true == "dropper_length" and error > 0 and found == "dropper_missing")


def one(i: int, args, base, engine, out: Path) -> dict:
    model = base.catenary
    lo, hi = base.section()
    rng = np.random.default_rng([args.seed, i])
    defect = draw_defect(model, rng, lo + 10.0, hi - 10.0)
    speed = base.speed * (1.0 + float(rng.uniform(-0.02, 0.02)))
    record = make_record(base, defect, speed, 0.05, rng, out / f"record-{i:02d}.csv")
    t0 = time.perf_counter()
    res = locate(record, base, out / f"search-{i:02d}", engine)
    wall = time.perf_counter() - t0
    x_true = defect_position(model, defect)
    best = res["best"]
    strict, equiv = type_found(defect.type, defect.error, best["type"])
    row = {"record": i, "defect": {k: v for k, v in vars(defect).items() if v not in (0, 0.0, None, 1.0)},
           "true_position_m": x_true, "true_speed_kmh": speed * 3.6, "found": best["label"],
           "found_speed_kmh": best["speed_kmh"], "position_error_m": best["position_m"] - x_true,
           "interval_m": dropper_interval(model, x_true),
           "position_found": abs(best["position_m"] - x_true) <= dropper_interval(model, x_true),
           "type_found_strict": strict, "type_found": equiv, "search_s": wall, "runs": res["runs"],
           "load_1min": os.getloadavg()[0]}
    print(json.dumps(row), flush=True)
    return row


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--records", type=int, default=20)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--out", default="out/locate-benchmark")
    p.add_argument("--line", default="en50318-2002")
    p.add_argument("--pantograph", default="en50318-2mass")
    p.add_argument("--speed", default="300 km/h")
    p.add_argument("--section", type=float, nargs=2, default=None)
    p.add_argument("--table", default=None, help="print the rows of this recognition.json (or a log of rows) as markdown")
    p.add_argument("--example", default=None, help="write the recognition example's record here, search nothing")
    args = p.parse_args()
    base = base_simulation(resolve(args.line, "catenary"), resolve(args.pantograph, "pantograph"), args.speed)
    if args.section:
        base = replace(base, analysis=replace(base.analysis, section=tuple(args.section)))
    if args.table:
        text = Path(args.table).read_text()
        try:
            rows = json.loads(text)["rows"]
        except ValueError:  # the benchmark's log: one row per line
            rows = [json.loads(line) for line in text.splitlines() if line.startswith("{\"record")]
        print(table(rows))
        print(json.dumps(summarise(rows), indent=1))
        return None
    if args.example:
        return example(args, base, Path(args.example))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    from pantocat.studies.engine import Engine

    with Engine(n_workers=args.workers) if args.workers else _nothing() as engine:
        rows = [one(i, args, base, engine, out) for i in range(args.records)]
    summary = summarise(rows)
    (out / "recognition.json").write_text(json.dumps({"summary": summary, "rows": rows}, indent=1))
    print(json.dumps(summary, indent=1))


def example(args, base, path: Path) -> None:
    """Record 0 of the seed as a small CSV (the section ± 10 m, every third sample)."""
    import tempfile

    rng = np.random.default_rng([args.seed, 0])
    lo, hi = base.section()
    defect = draw_defect(base.catenary, rng, lo + 10.0, hi - 10.0)
    speed = base.speed * (1.0 + float(rng.uniform(-0.02, 0.02)))
    with tempfile.TemporaryDirectory() as tmp:
        full = make_record(base, defect, speed, 0.05, rng, Path(tmp) / "record.csv", every=3)
        rows = full.read_text().splitlines()
    keep = [r for r in rows[1:] if lo - 10.0 <= float(r.split(",")[0]) <= hi + 10.0]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join([rows[0], *keep]) + "\n")
    print(f"wrote {path}: {len(keep)} rows; made with {defect} at {speed * 3.6:.2f} km/h")


def table(rows: list[dict]) -> str:
    """The rows as the markdown table of docs/defects.md."""
    out = ["| # | defect (drawn) | at | speed | found | position error | type | search |",
           "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        d = {k: v for k, v in r["defect"].items() if k not in ("type", "position", "end", "span", "dropper", "support")}
        size = ", ".join(f"{k} {v:.4g}" for k, v in d.items())
        out.append(f"| {r['record']} | {r['defect']['type']} {size} | {r['true_position_m']:.1f} m | "
                   f"{r['true_speed_kmh']:.1f} km/h | {r['found']} at {r['found_speed_kmh']:.1f} km/h | "
                   f"{r['position_error_m']:+.1f} m | {'yes' if r['type_found_strict'] else ('slack = broken' if r['type_found'] else 'no')} | "
                   f"{r['search_s']:.0f} s |")
    return "\n".join(out)


def summarise(rows: list[dict]) -> dict:
    t = [r["search_s"] for r in rows]
    return {"records": len(rows), "position_found": sum(r["position_found"] for r in rows) / len(rows),
            "type_found": sum(r["type_found"] for r in rows) / len(rows),
            "type_found_strict": sum(r["type_found_strict"] for r in rows) / len(rows),
            "search_s_first": t[0], "search_s_median": float(np.median(t)), "search_s_max": max(t),
            "load_1min_mean": float(np.mean([r["load_1min"] for r in rows]))}


class _nothing:
    def __enter__(self):
        return None

    def __exit__(self, *exc):
        return None


if __name__ == "__main__":
    main()
