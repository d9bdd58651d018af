"""Dynamic stiffness of several pantographs in one figure, from the ``frf.csv`` files that
``pantocat frf`` writes, and the largest relative change between two FRFs (a mode-count check).

``python -m pantocat.studies.frf_compare OUT.png LABEL=DIR/frf.csv ...`` draws |K| and its phase
against frequency (log axes) and prints the local minima of |K| (near the strips-free resonances)
and maxima (near the strips-held ones) of each curve, sampled at the FRF's points.
"""
from __future__ import annotations

import csv
import sys
from pathlib import Path

import numpy as np


def read_frf_csv(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies (Hz) and complex dynamic stiffness (N/m) of an ``frf.csv``."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    freq = np.array([float(r["frequency_Hz"]) for r in rows])
    k = np.array([complex(float(r["K_re_N_per_m"]), float(r["K_im_N_per_m"])) for r in rows])
    return freq, k


def extrema(freq: np.ndarray, k: np.ndarray) -> tuple[list[float], list[float]]:
    """Frequencies (Hz) of the sampled local minima and maxima of |K| (interior points)."""
    a = np.abs(k)
    lows = [float(freq[i]) for i in range(1, len(a) - 1) if a[i] < a[i - 1] and a[i] < a[i + 1]]
    highs = [float(freq[i]) for i in range(1, len(a) - 1) if a[i] > a[i - 1] and a[i] > a[i + 1]]
    return lows, highs


def max_relative_change(k_ref: np.ndarray, k_new: np.ndarray) -> float:
    """max |K_new - K_ref| / |K_ref| over the common frequencies."""
    return float(np.max(np.abs(k_new - k_ref) / np.abs(k_ref)))


def figure(curves: list[tuple[str, np.ndarray, np.ndarray]]):
    import matplotlib.pyplot as plt

    fig, (ax, ph) = plt.subplots(2, 1, figsize=(7.5, 6.0), sharex=True, gridspec_kw={"height_ratios": [2, 1]})
    for label, freq, k in curves:
        ax.loglog(freq, np.abs(k), marker=".", label=label)
        ph.semilogx(freq, np.degrees(np.angle(k)) % 360.0, marker=".", label=label)   # 0-360: no wrap at 180
    ax.set_ylabel("|K| = |F / u| at the strips [N/m]")
    ax.set_title("Dynamic stiffness at the strips (strips driven together, 2 mm)", fontsize=10)
    ax.grid(which="both", alpha=0.3)
    ax.legend(fontsize=8)
    ph.set_xlabel("frequency [Hz]")
    ph.set_ylabel("phase [deg, 0-360]")
    ph.grid(which="both", alpha=0.3)
    fig.tight_layout()
    return fig


def main(argv: list[str]) -> int:
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    from ..post.output import save_figure

    curves = []
    for spec in argv[1:]:
        label, path = spec.split("=", 1)
        freq, k = read_frf_csv(path)
        curves.append((label, freq, k))
        lows, highs = extrema(freq, k)
        print(f"{label}: |K| minima at {', '.join(f'{f:.2f}' for f in lows)} Hz; maxima at "
              f"{', '.join(f'{f:.2f}' for f in highs)} Hz")
    save_figure(figure(curves), Path(argv[0]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
