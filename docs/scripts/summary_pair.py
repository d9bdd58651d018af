"""Two runs' statistics side by side: per pantograph, mean, sigma, F_max, F_min and the
statistical max/min (mean +- 3 sigma) of a reference run folder and another, with the relative
differences (other - reference). Reads each folder's summary.json (``pantocat run --out``).

    python docs/scripts/summary_pair.py REFERENCE_DIR OTHER_DIR [--json OUT.json]

Used for the two-pantograph comparison on the long line in docs/cosimulation.md.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

QUANTITIES = (("mean", "mean_N"), ("σ", "std_N"), ("F_max", "max_N"), ("F_min", "min_N"),
              ("stat max", "stat_max_N"), ("stat min", "stat_min_N"), ("contact loss %", "contact_loss_pct"))


def rows(reference: dict, other: dict) -> list[dict]:
    """One row per pantograph and quantity: both values, the difference in N and in %."""
    out = []
    others = {p["name"]: p for p in other["pantographs"]}
    for p in reference["pantographs"]:
        q = others[p["name"]]
        for label, key in QUANTITIES:
            a, b = p["stats"][key], q["stats"][key]
            out.append({"pantograph": p["name"], "quantity": label, "reference": a, "other": b,
                        "difference": b - a, "percent": 100.0 * (b - a) / a if a else None})
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("reference")
    ap.add_argument("other")
    ap.add_argument("--json")
    args = ap.parse_args()
    ref, oth = (json.loads((Path(d) / "summary.json").read_text()) for d in (args.reference, args.other))
    table = rows(ref, oth)
    print(f"| pantograph | quantity | {ref['solver']} | {oth['solver']} | difference |")
    print("|---|---|---:|---:|---:|")
    for r in table:
        pct = f" ({r['percent']:+.2f} %)" if r["percent"] is not None else ""
        print(f"| {r['pantograph']} | {r['quantity']} | {r['reference']:.2f} | {r['other']:.2f} | "
              f"{r['difference']:+.2f}{pct} |")
    for s in (ref, oth):
        print(f"{s['solver']}: wall {s['wall_time_s']:.0f} s, {s['steps']} steps")
    if args.json:
        Path(args.json).write_text(json.dumps({"reference": args.reference, "other": args.other, "rows": table},
                                              indent=1))


if __name__ == "__main__":
    main()
