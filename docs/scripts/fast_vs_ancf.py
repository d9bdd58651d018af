"""Figure and table for docs/performance.md: the fast solver (tensioned-beam wires, mode: fast)
against Exudyn's monolithic solver with ANCF wires on the EN 50318 case at 300 km/h.

    python docs/scripts/fast_vs_ancf.py docs/img/fast-vs-ancf-300kmh.png   [--quick: a short stretch]
"""
from dataclasses import replace

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from pantocat.catenary.statics import find_static_equilibrium  # noqa: E402
from pantocat.config.registry import resolve  # noqa: E402
from pantocat.config.simulation import load_simulation, with_mode  # noqa: E402
from pantocat.post.compare import filtered_force, statistics_table  # noqa: E402
from pantocat.solver.registry import simulate  # noqa: E402
from _quick import positional, quick_requested, shorten  # noqa: E402


def main(out: str, quick: bool = False) -> None:
    cfg = load_simulation(resolve("en50318-300kmh", "study"))
    cfg = replace(cfg, output=replace(cfg.output, solution_file=False))
    if quick:
        cfg = shorten(cfg)
    static = find_static_equilibrium(cfg.catenary, cfg.solver.element_length, n_probes=1)
    ancf = simulate(cfg, static=static)
    fast = simulate(replace(cfg, solver=with_mode(cfg.solver, "fast")), static=static)
    for r in statistics_table(fast, ancf):
        print(f"{r['quantity']:8s} ANCF {r['reference']:8.2f}  fast {r['value']:8.2f}  {100 * r['rel_diff']:+.2f} %")
    print(f"dynamics: ANCF {ancf.wall_time['dynamics']:.1f} s, fast {fast.wall_time['dynamics']:.1f} s")
    lo, hi = cfg.section()
    fig, ax = plt.subplots(figsize=(11, 4))
    for r, label, style in ((ancf, "Exudyn monolithic, ANCF wires", dict(color="tab:blue", lw=1.4)),
                            (fast, "fast solver, tensioned-beam wires", dict(color="tab:red", lw=1.0, ls="--"))):
        ax.plot(r.positions["pantograph"], filtered_force(r, "pantograph", cfg.analysis.filter_hz), label=label, **style)
    ax.axvspan(lo, hi, color="0.9", zorder=0, label="analysis section")
    ax.set_xlabel("pantograph position [m]")
    ax.set_ylabel("contact force, 20 Hz [N]")
    ax.set_title("EN 50318 reference, 300 km/h: fast solver vs ANCF reference")
    ax.legend(fontsize=8, loc="upper left")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    main(positional("fast-vs-ancf-300kmh.png"), quick_requested())
