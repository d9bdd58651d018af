"""Figure and table for docs/defects.md: the contact force of the EN 50318 line at 300 km/h on the
fast solver, healthy and with a hard spot and a broken dropper
(models/catenaries/en50318-2002-defects.yaml), and the defects' static height changes.

    python docs/scripts/defect_signatures.py docs/img/defect-signatures-300kmh.png   [--quick: a short stretch]
"""
from dataclasses import replace

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from pantocat.catenary.defects import defect_x  # noqa: E402
from pantocat.config.registry import resolve  # noqa: E402
from pantocat.config.simulation import load_simulation  # noqa: E402
from pantocat.post.compare import filtered_force, statistics_table  # noqa: E402
from pantocat.solver.registry import simulate  # noqa: E402
from pantocat.studies.static import static_analysis  # noqa: E402
from _quick import positional, quick_requested, shorten  # noqa: E402


def run(study: str, quick: bool):
    cfg = load_simulation(resolve(study, "study"))
    cfg = replace(cfg, output=replace(cfg.output, solution_file=False))
    if quick:  # a stretch that passes the broken dropper at 270 m
        cfg = replace(shorten(cfg), pantographs=(replace(cfg.pantographs[0], start=250.0),))
        cfg = replace(cfg, analysis=replace(cfg.analysis, section=(256.0, 280.0)))
    return cfg, simulate(cfg)


def main(out: str, quick: bool = False) -> None:
    cfg_h, healthy = run("en50318-300kmh-fast", quick)
    cfg_d, defective = run("en50318-300kmh-fast-defects", quick)
    for r in statistics_table(defective, healthy):
        print(f"{r['quantity']:8s} healthy {r['reference']:8.2f}  defects {r['value']:8.2f}  {100 * r['rel_diff']:+.1f} %")
    if not quick:
        for d in static_analysis(cfg_d.catenary, span=5).to_dict()["defects"]:
            print(f"{d['type']:16s} x = {d['x_m']:7.2f} m  static height change {d['static_height_change_mm']:+.1f} mm")
    lo, hi = cfg_h.section()
    fig, ax = plt.subplots(figsize=(11, 4))
    fc = cfg_h.analysis.filter_hz
    for r, label, style in ((healthy, "healthy line", dict(color="tab:blue", lw=1.2)),
                            (defective, "hard spot + broken dropper", dict(color="tab:red", lw=1.0))):
        ax.plot(r.positions["pantograph"], filtered_force(r, "pantograph", fc), label=label, **style)
    for d in cfg_d.catenary.defects:
        x = defect_x(cfg_d.catenary, d)
        ax.axvline(x, color="0.3", ls=":", lw=1)
        ax.text(x, 0.97, " " + d.type.replace("_", " "), fontsize=8, ha="left", va="top",
                transform=ax.get_xaxis_transform())
    ax.axvspan(lo, hi, color="0.92", zorder=0, label="analysis section")
    ax.set_xlim(lo - 20, hi + 20) if not quick else None
    ax.set_xlabel("pantograph position [m]")
    ax.set_ylabel(f"contact force, {fc:g} Hz [N]")
    ax.set_title("EN 50318 line, 300 km/h, fast solver: healthy and with defects")
    ax.legend(fontsize=8, loc="lower left")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("max |ΔF| (N):", float(np.max(np.abs(filtered_force(defective, "pantograph", fc)
                                                - filtered_force(healthy, "pantograph", fc)))))


if __name__ == "__main__":
    main(positional("defect-signatures-300kmh.png"), quick_requested())
