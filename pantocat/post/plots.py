"""Figures people look at: static geometry, elasticity, contact force along the line, uplift, speed
sweeps. One style for all of them (:data:`STYLE`, applied on import): units in brackets on every
axis, the analysis section shaded the same way everywhere (:func:`mark_section`), text sizes that
stay readable when a figure is shown at report width (~1000 px)."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")  # headless: files only
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

STYLE = {
    "font.size": 11, "axes.titlesize": 11, "axes.labelsize": 11, "xtick.labelsize": 10, "ytick.labelsize": 10,
    "legend.fontsize": 9, "legend.framealpha": 0.85, "axes.grid": True, "grid.alpha": 0.3, "lines.linewidth": 1.2,
    "savefig.dpi": 120, "figure.dpi": 120, "axes.spines.top": False, "axes.spines.right": False,
}
SECTION = {"color": "tab:green", "alpha": 0.08}


def apply_style() -> None:
    """The project's plot style (also applied when this module is imported)."""
    matplotlib.rcParams.update(STYLE)


apply_style()


def mark_section(ax, section: tuple[float, float], label: str | None = "analysis section") -> None:
    """Shade the analysis section on an axis whose x is a position along the line (m)."""
    ax.axvspan(*section, **SECTION, label=label, zorder=0)


def static_geometry_figure(report, sag_scale: float | None = None):
    """Wires and droppers of the whole line, vertical sag exaggerated so it can be seen."""
    sol = report.solution
    geo, model = sol.geometry, sol.model
    cw = sol.wire_dy("contact_wire")
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(12, 6.5), gridspec_kw={"height_ratios": [3, 2]})
    if sol.handles.messenger_wire is not None:
        mw = sol.wire_dy("messenger_wire")
        # exaggerate the sags by the same factor about each wire's support level
        scale = sag_scale or max(1.0, 0.25 * model.encumbrance / max(np.ptp(cw), 1e-3))
        y_cw = cw * scale
        y_mw = model.encumbrance + (mw) * 1.0
        ax.plot(geo.node_x, y_mw, color="tab:blue", lw=1.2, label="messenger wire (true scale)")
        ax.plot(geo.node_x, y_cw, color="tab:red", lw=1.2, label=f"contact wire (sag x{scale:.0f})")
        for x, i in zip(geo.dropper_x, geo.dropper_nodes):
            ax.plot([x, x], [y_cw[i], y_mw[i]], color="0.5", lw=0.6)
        ax.plot(geo.support_x, np.full_like(geo.support_x, model.encumbrance), "k^", ms=6, label="supports")
    else:
        ax.plot(geo.node_x, cw * 1e3, color="tab:red", lw=1.2, label="contact wire")
        ax.plot(geo.support_x, np.zeros_like(geo.support_x), "k^", ms=6, label="supports")
    ax.set_ylabel("height above CW support level [m]" if sol.handles.messenger_wire is not None else
                  "contact wire height [mm]")
    ax.set_title(f"{model.name}: static equilibrium")
    ax.legend(loc="lower right", fontsize=8)
    ax.grid(alpha=0.3)
    ax2.plot(geo.node_x, cw * 1e3, color="tab:red", lw=1, label="contact wire, static")
    if len(geo.dropper_x):
        ax2.plot(geo.dropper_x, geo.design_height_at_droppers * 1e3, "k.", ms=4, label="design height at droppers")
    ax2.set_xlabel("position along the line [m]")
    ax2.set_ylabel("CW height [mm]")
    ax2.legend(loc="lower right", fontsize=8)
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def elasticity_figure(report):
    sol = report.solution
    x0 = sol.model.support_x[report.span]
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(report.elasticity_x - x0, report.elasticity * 1e3, "o-", color="tab:green")
    for xd in sol.model.dropper_positions[report.span]:
        ax.axvline(xd, color="0.85", lw=0.8, zorder=0)
    ax.set_xlabel(f"position in span {report.span + 1} [m] (grey: droppers)")
    ax.set_ylabel("elasticity [mm/N]")
    ax.set_title(f"{sol.model.name}\nstatic elasticity under {report.probe_force:g} N, "
                 f"non-uniformity {100 * report.nonuniformity:.1f} %", fontsize=10)
    ax.grid(alpha=0.3)
    ax.set_ylim(bottom=0)
    fig.tight_layout()
    return fig


def contact_force_figure(result, summary: dict):
    """Contact force against position, raw and 20 Hz filtered, one panel per pantograph."""
    from .statistics import lowpass

    cfg = result.config
    section = cfg.section()
    n = len(cfg.pantographs)
    fig, axes = plt.subplots(n, 1, figsize=(12, 3.6 * n), squeeze=False, sharex=True)
    dt = float(np.median(np.diff(result.time)))
    for ax, p, entry in zip(axes[:, 0], cfg.pantographs, summary["pantographs"]):
        x = result.positions[p.name]
        raw = result.total_force(p.name)
        ax.plot(x, raw, color="0.65", lw=0.6, label="raw")
        ax.plot(x, lowpass(raw, dt, cfg.analysis.filter_hz), color="tab:blue", lw=1.2,
                label=f"filtered {cfg.analysis.filter_hz:g} Hz")
        mark_section(ax, section)
        st = entry["stats"]
        for v, style in ((st["mean_N"], "-"), (st["stat_max_N"], "--"), (st["stat_min_N"], "--")):
            ax.hlines(v, *section, colors="tab:green", linestyles=style, lw=1)
        for xs in cfg.catenary.support_x:
            ax.axvline(xs, color="0.85", lw=0.7, zorder=0)
        ax.axhline(0, color="k", lw=0.6)
        ax.set_ylabel("contact force [N]")
        ax.set_title(f"{p.name} ({p.model.name}) at {cfg.speed * 3.6:.0f} km/h: mean {st['mean_N']:.1f} N, "
                     f"sigma {st['std_N']:.1f} N, loss {st['contact_loss_pct']:.2f} %", fontsize=10)
        ax.legend(loc="upper right", fontsize=8, ncol=3)
        ax.grid(alpha=0.3)
    xs = np.concatenate([result.positions[p.name] for p in cfg.pantographs])
    axes[-1, 0].set_xlim(xs.min(), xs.max())
    axes[-1, 0].set_xlabel("position along the line [m] (grey: supports)")
    fig.tight_layout()
    return fig


def uplift_figure(result, summary: dict):
    """Contact-wire uplift at the supports of the section against the leading pantograph's position."""
    cfg = result.config
    section = cfg.section()
    lead = max(cfg.pantographs, key=lambda p: p.start)
    x = result.positions[lead.name]
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 4), gridspec_kw={"width_ratios": [3, 1.3]})
    sel = np.where((result.support_x >= section[0] - 1e-9) & (result.support_x <= section[1] + 1e-9))[0]
    for j in sel:
        ax.plot(x, result.support_uplift[:, j] * 1e3, lw=1, label=f"support at {result.support_x[j]:g} m")
    mark_section(ax, section, label=None)
    ax.set_xlabel(f"position of '{lead.name}' [m] (shaded: analysis section)")
    ax.set_ylabel("uplift at support [mm]")
    peak = summary["uplift_max_mm"]
    ax.set_title("contact wire uplift at the supports of the section " + (
        f"(max {peak:.1f} mm)" if peak is not None and np.isfinite(peak) else "(the section holds no support)"),
        fontsize=10)
    if len(sel):  # a section may hold no support
        ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    ax2.bar(result.support_x, result.support_uplift.max(axis=0) * 1e3, width=0.4 * np.min(np.diff(result.support_x)),
            color=["tab:blue" if j in sel else "0.7" for j in range(len(result.support_x))])
    ax2.set_xlabel("support position [m] (blue: in the section)")
    ax2.set_ylabel("max uplift [mm]")
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def sweep_figure(result: dict):
    """Mean, mean +- 3 sigma, actual max and min of each pantograph's force, and uplift, against
    speed (a speed sweep) or case by case (a parametric study)."""
    by_speed = result.get("parameter") == "speed"
    v = np.array([c["speed_kmh"] for c in result["cases"]]) if by_speed else np.arange(len(result["cases"]))
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True, gridspec_kw={"height_ratios": [3, 1.4]})
    for k, name in enumerate(p["name"] for p in result["cases"][0]["pantographs"]):
        st = {q: np.array([c["pantographs"][k][q] for c in result["cases"]], dtype=float)  # None (JSON NaN) -> nan
              for q in ("mean_N", "std_N", "max_N", "min_N")}
        color = f"C{k}"
        ax.plot(v, st["mean_N"], "o-", color=color, label=f"{name}: mean")
        ax.fill_between(v, st["mean_N"] - 3 * st["std_N"], st["mean_N"] + 3 * st["std_N"], color=color, alpha=0.15,
                        label=f"{name}: mean +- 3 sigma")
        ax.plot(v, st["max_N"], "^--", color=color, lw=0.8, label=f"{name}: actual max / min")
        ax.plot(v, st["min_N"], "v--", color=color, lw=0.8)
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_ylabel("contact force, 20 Hz [N]")
    ax.set_title(f"{result['sweep']} (statistics over each case's analysis section)")
    ax.legend()
    ax2.plot(v, np.array([c["uplift_max_mm"] for c in result["cases"]], dtype=float), "s-", color="tab:green")
    ax2.set_ylabel("max uplift at supports [mm]")
    if by_speed:
        ax2.set_xlabel("train speed [km/h]")
    else:
        ax2.set_xticks(v, [c["name"] for c in result["cases"]], rotation=20, ha="right")
        ax2.set_xlabel("case")
    fig.tight_layout()
    return fig
