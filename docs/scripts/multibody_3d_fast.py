"""The 3D multibody pantograph on the fast catenary against the 3D monolithic ANCF run: the EN 50317
statistics of both and, per strip, the lateral contact position at every support passed
(docs/multibody-pantograph.md, "In 3D on the fast catenary").

    python docs/scripts/multibody_3d_fast.py            [--quick: the first 30 m]
"""
from __future__ import annotations

import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "docs" / "scripts"))

from _quick import quick_requested, shorten  # noqa: E402
from pantocat.config.simulation import load_simulation, with_mode  # noqa: E402
from pantocat.post.compare import statistics_table  # noqa: E402
from pantocat.solver.registry import simulate  # noqa: E402


def main(quick: bool) -> None:
    cfg = load_simulation(ROOT / "studies" / "en50318-300kmh-multibody-3d-fast.yaml")
    cfg = replace(cfg, output=replace(cfg.output, solution_file=False))
    if quick:
        cfg = shorten(cfg)
    runs = {}
    for mode in ("fast_cosim", "monolithic"):
        t0 = time.perf_counter()
        runs[mode] = simulate(replace(cfg, solver=with_mode(cfg.solver, mode)))
        print(f"{mode}: {time.perf_counter() - t0:.1f} s wall (dynamics {runs[mode].wall_time['dynamics']:.1f} s)")
    fast, mono = runs["fast_cosim"], runs["monolithic"]
    print("| quantity | monolithic 3D | fast_cosim 3D | difference |\n|---|---:|---:|---:|")
    for row in statistics_table(fast, mono):
        print(f"| {row['quantity']} | {row['reference']:.3f} | {row['value']:.3f} | {100 * row['rel_diff']:+.3f} % |")
    for a, b in zip(fast.strips, mono.strips):
        x = fast.positions[a.pantograph] + a.x_offset
        at = [int(np.argmin(np.abs(x - s))) for s in cfg.catenary.support_x if x[0] < s <= x[-1]]
        print(f"{a.strip}: lateral at the supports {np.round(b.lateral[at] * 1e3, 2).tolist()} mm (monolithic), "
              f"largest difference {np.max(np.abs(a.lateral[at] - b.lateral[at]), initial=0.0) * 1e3:.4f} mm; "
              f"whole run {np.max(np.abs(a.lateral - b.lateral)) * 1e3:.4f} mm; zones the same: "
              f"{np.array_equal(a.zone, b.zone)}")
    print(f"force mismatch RMS {fast.info['force_mismatch_rms_N']:.3f} N")


if __name__ == "__main__":
    main(quick_requested())
