"""Record, or compare against a record, what every shipped study computes over a short stretch:
the strips' force and height series, the support uplift and the lateral positions, per study.

A refactoring that claims to change no result is checked with it: record on the old code, compare
on the new (bitwise, or within a relative tolerance).

    python benchmarks/regression.py record DIR [--only NAME ...] [--flexible]
    python benchmarks/regression.py compare DIR [--rtol 1e-9] [--only NAME ...] [--flexible]
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tests.studies.test_study_files import kind, short, simulations  # noqa: E402  (one definition of "short")
from pantocat.solver.registry import simulate  # noqa: E402


def series(path: Path) -> dict[str, np.ndarray]:
    cfg = short(simulations(path)[-1])
    r = simulate(cfg)
    out = {"time": r.time, "support_uplift": r.support_uplift}
    for s in r.strips:
        out[f"force/{s.pantograph}/{s.strip}"] = s.force
        out[f"height/{s.pantograph}/{s.strip}"] = s.height
        for extra in ("lateral", "zone", "lateral_force"):   # 3D strip series
            if getattr(s, extra, None) is not None:
                out[f"{extra}/{s.pantograph}/{s.strip}"] = np.asarray(getattr(s, extra), dtype=float)
    return out


def studies(only: list[str], flexible: bool) -> list[Path]:
    # switch studies are not simulation files (study: switch): tests/studies/test_switch.py runs them
    paths = [p for p in sorted((ROOT / "studies").glob("*.yaml")) if kind(p) != "switch"]
    if only:
        paths = [p for p in paths if p.stem in only]
    elif not flexible:
        paths = [p for p in paths if "flexible" not in p.stem]
    return paths


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("action", choices=("record", "compare"))
    ap.add_argument("folder", type=Path)
    ap.add_argument("--rtol", type=float, default=0.0)
    ap.add_argument("--only", nargs="*", default=[])
    ap.add_argument("--flexible", action="store_true", help="the studies with flexible bodies too (minutes each)")
    a = ap.parse_args()
    a.folder.mkdir(parents=True, exist_ok=True)
    bad = 0
    for path in studies(a.only, a.flexible):
        ref_file = a.folder / f"{path.stem}.npz"
        if a.action == "compare" and not ref_file.exists():
            print(f"new  {path.stem}: not in the record")
            continue
        got = series(path)
        if a.action == "record":
            np.savez(ref_file, **{k.replace("/", "|"): v for k, v in got.items()})
            print(f"recorded {path.stem}: {len(got)} series")
            continue
        ref = {k.replace("|", "/"): v for k, v in np.load(ref_file).items()}
        worst, why = 0.0, ""
        for key in sorted(set(ref) | set(got)):
            if key not in ref or key not in got or np.shape(ref[key]) != np.shape(got[key]):
                worst, why = np.inf, f"{key}: missing or reshaped"
                break
            scale = max(float(np.max(np.abs(ref[key]), initial=0.0)), 1e-300)
            d = float(np.max(np.abs(got[key] - ref[key]), initial=0.0)) / scale
            if d > worst:
                worst, why = d, key
        ok = worst <= a.rtol
        bad += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {path.stem}: max relative difference {worst:.3g} ({why})")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
