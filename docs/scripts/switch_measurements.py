"""The figures of docs/railway-switch.md: the switch pass of studies/switch-30kmh.yaml over the
stretch where the turnout wire meets the bow, with the time step halved, the wire's elements
halved, and the switch mirrored; the wire's path across the bow and the forces per part.

    python docs/scripts/switch_measurements.py docs/img [--quick]
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import time
from pathlib import Path

import numpy as np

from pantocat.config.switch import load_switch_study
from pantocat.studies.switch import Recorder, outcome
from pantocat.solver import switch as solver

ROOT = Path(__file__).resolve().parents[2]
KEYS = ("peak_horn_normal_N", "peak_horn_lateral_N", "peak_horn_along_track_N", "peak_strip_normal_N",
        "min_horn_clearance_mm", "bow_lowest_mm")


def one(study):
    rec = Recorder(study)
    t = time.perf_counter()
    info = solver.run(study, rec)
    series = rec.arrays()
    return outcome(series, study), series, info, time.perf_counter() - t


def figure(study, series, path: Path) -> None:
    import matplotlib.pyplot as plt  # noqa: PLC0415 - the figure only
    fig, ax = plt.subplots(1, 4, figsize=(18, 4))
    horns = study.pantograph.horn_profile
    half = study.pantograph.strips[0].length / 2
    x = series["x"]
    wire = series["turnout/head/strip:wire"].copy()
    wire[~(np.abs(wire[:, 0] - x) < 0.05)] = np.nan  # the closest point of the wire near the strip's plane only
    ax[0].plot(wire[:, 2], x, label="turnout wire at the bow's plane")
    ax[0].axvline(study.line.main_wire.lateral_position, color="C3", label="main wire (rigid)")
    ax[0].axvspan(-half, half, color="0.85", label="strip")
    ax[0].axvline(horns.bow_width / 2, color="k", ls=":", label="horn tips")
    ax[0].axvline(-horns.bow_width / 2, color="k", ls=":")
    ax[0].set(xlabel="lateral on the bow (m)", ylabel="train position x (m)", title="plan: the wire across the bow")
    ax[0].legend(fontsize=7)
    z = np.linspace(-horns.bow_width / 2, horns.bow_width / 2, 101)
    top = np.where(np.abs(z) <= half, 0.0, -horns.drop * (np.abs(z) - half) / (horns.bow_width / 2 - half))
    for i in np.linspace(0, len(x) - 1, 6).astype(int):
        ax[1].plot(z, 1e3 * (top + series["strip_y"][i][0]), color="0.6", lw=0.8)
    ax[1].plot(wire[:, 2], 1e3 * wire[:, 1], label="turnout wire at the bow's plane")
    ax[1].set(xlabel="lateral (m)", ylabel="height (mm)", title="side view across the bow (head outline grey)")
    ax[1].legend(fontsize=7)
    for name in ("turnout/head/horn_right", "turnout/head/horn_left", "turnout/head/strip", "main/head/strip"):
        ax[2].plot(series["t"], series[f"{name}:normal"], label=name)
    ax[2].set(xlabel="t (s)", ylabel="normal force (N)", title="contact forces per part")
    ax[2].legend(fontsize=7)
    tips = sorted(k for k in series if k.startswith("tip:"))  # one per horn tip the wire passes
    tip = series[next((k for k in tips if "right" in k), tips[0])]
    ax[3].plot(series["t"], tip[:, 1] * 1e3)
    passing = np.flatnonzero(np.diff(np.sign(tip[:, 0])) != 0)
    for i in passing[:1]:
        ax[3].axvline(series["t"][i], color="k", ls=":", label="the wire passes the tip at the bow")
    ax[3].axhline(0.0, color="C3", lw=0.8)
    ax[3].set(xlabel="t (s)", ylabel="clearance (mm)",
              title="clearance at the right horn tip\n(wire underside above the tip's underside)")
    ax[3].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("out", type=Path)
    ap.add_argument("--quick", action="store_true", help="a shorter stretch (tests)")
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    base = load_switch_study(ROOT / "studies/switch-30kmh.yaml")
    base = dataclasses.replace(base, start=5.5, end=8.6 if a.quick else 10.5)
    cases = {"reference": base, "step_halved": dataclasses.replace(base, time_step=base.time_step / 2),
             "elements_halved": dataclasses.replace(base, line=dataclasses.replace(
                 base.line, element_length=base.line.element_length / 2)),
             "mirrored": dataclasses.replace(base, line=base.line.mirrored())}
    results, ref_series = {}, None
    for name, study in cases.items():
        w, series, info, wall = one(study)
        ref_series = series if name == "reference" else ref_series
        results[name] = {"switch": w, "wall_s": wall, "steps": info["steps"], "elements": info["elements"]}
    ref = results["reference"]["switch"]
    print(f"{'case':<16} outcome   " + " ".join(f"{k:>24}" for k in KEYS) + "   wall s")
    for name, r in results.items():
        w = r["switch"]
        diff = ["" if ref[k] in (None, 0) or w[k] is None else f"{100 * (w[k] / ref[k] - 1):+.2f} %" for k in KEYS]
        print(f"{name:<16} {w['outcome']:<9} " + " ".join(f"{(w[k] or 0):>14.2f} {d:>9}" for k, d in zip(KEYS, diff))
              + f"   {r['wall_s']:.1f}")
    (a.out / "switch-measurements.json").write_text(json.dumps(results, indent=1, default=float))
    figure(base, ref_series, a.out / "switch-pass.png")


if __name__ == "__main__":
    main()
