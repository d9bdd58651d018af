"""Lateral results of a 3D run: where on the strips the wire ran, how long it was off the working
length, and the strip use (contact time and the wear proxy ∫F·v dt over lateral bins: Archard's
law makes strip wear proportional to force times sliding distance)."""
from __future__ import annotations

import numpy as np

from ..pantograph.head3d import OFF_BOW, ON_HORN, ON_STRIP
from ..solver.result import RunResult

BIN_WIDTH = 0.05  # m, lateral bins of the strip-use histogram


def _strips3d(result: RunResult, pantograph: str) -> list:
    return [s for s in result.strips_of(pantograph) if getattr(s, "lateral", None) is not None]


def _in_section(result: RunResult, pantograph: str, x_offset: float) -> np.ndarray:
    a, b = result.config.section()
    x = result.positions[pantograph] + x_offset
    return (x >= a) & (x <= b)


def sliding_speed(result: RunResult, strip) -> np.ndarray:
    """m/s of the wire over the strip: the train speed along the track and the lateral rate."""
    du = np.gradient(strip.lateral, result.time) if len(result.time) > 1 else np.zeros_like(strip.lateral)
    return np.sqrt(result.config.speed ** 2 + du ** 2)


def strip_use(result: RunResult, strip, sel: np.ndarray) -> dict:
    """Histogram over lateral bins (m from the centre line) of contact time (s) and ∫F·v dt (N·m)."""
    half = strip.head.half_width
    n = int(np.ceil(half / BIN_WIDTH))
    edges = np.arange(-n, n + 1) * BIN_WIDTH
    dt = np.gradient(result.time) if len(result.time) > 1 else np.zeros_like(result.time)
    touching = sel & (strip.force > 0) & (strip.zone != OFF_BOW)
    u = strip.lateral[touching]
    time, _ = np.histogram(u, edges, weights=dt[touching])
    wear, _ = np.histogram(u, edges, weights=(strip.force * sliding_speed(result, strip) * dt)[touching])
    return {"bin_edges_m": edges, "contact_time_s": time, "force_sliding_distance_Nm": wear,
            "total_force_sliding_distance_Nm": float(wear.sum())}


def lateral_block(result: RunResult, pantograph: str) -> dict:
    """The ``lateral`` block of a pantograph in ``summary.json`` (analysis section)."""
    strips = _strips3d(result, pantograph)
    if not strips:
        return {}
    sels = [_in_section(result, pantograph, s.x_offset) for s in strips]
    u = np.concatenate([s.lateral[sel] for s, sel in zip(strips, sels)])
    zone = np.concatenate([s.zone[sel] for s, sel in zip(strips, sels)])
    n = max(len(zone), 1)
    head = strips[0].head
    out = {
        "min_m": float(np.min(u)), "max_m": float(np.max(u)), "mean_m": float(np.mean(u)), "std_m": float(np.std(u)),
        "off_strip_pct": 100.0 * float(np.sum(zone != ON_STRIP)) / n,
        "on_horn_pct": 100.0 * float(np.sum(zone == ON_HORN)) / n,
        "off_bow_pct": 100.0 * float(np.sum(zone == OFF_BOW)) / n,
        **head.edges(),
        "max_lateral_force_N": float(max(np.max(np.abs(s.lateral_force[sel])) for s, sel in zip(strips, sels))),
        "strip_use": {s.strip: strip_use(result, s, sel) for s, sel in zip(strips, sels)},
    }
    left = [s.strip for s in strips if np.any(s.zone == OFF_BOW)]
    if left:
        first = min(float(result.time[np.argmax(s.zone == OFF_BOW)]) for s in strips if np.any(s.zone == OFF_BOW))
        out["warning"] = (f"the contact wire left the bow (beyond the horns) of strip(s) {', '.join(left)}, first at "
                          f"t = {first:.3f} s: no contact there (dewirement)")
    return out


def lateral_columns(result: RunResult, pantograph: str) -> dict[str, np.ndarray]:
    """timeseries.csv columns: per strip the lateral contact position and the zone (0 strip, 1 horn, 2 off)."""
    cols = {}
    for s in _strips3d(result, pantograph):
        cols[f"{pantograph}_{s.strip}_lateral_m"] = s.lateral
        cols[f"{pantograph}_{s.strip}_zone"] = s.zone
        cols[f"{pantograph}_{s.strip}_lateral_force_N"] = s.lateral_force
    return cols


def lateral_figure(result: RunResult):
    """Contact position on the strips along the line, with the strip ends and horn tips."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9, 4))
    head = None
    for p in result.config.pantographs:
        for s in _strips3d(result, p.name):
            ax.plot(result.positions[p.name] + s.x_offset, s.lateral * 1e3, lw=1, label=f"{p.name} / {s.strip}")
            head = s.head
    if head is not None:
        for v, style, label in ((head.length / 2, "--", "strip end"), (head.half_width, ":", "horn tip")):
            ax.axhline(v * 1e3, color="k", ls=style, lw=0.8, label=label)
            ax.axhline(-v * 1e3, color="k", ls=style, lw=0.8)
    cat = result.config.catenary
    if cat.lateral is not None:
        ax.plot(cat.support_x, np.asarray(cat.lateral.contact_wire) * 1e3, "kv", ms=5, label="stagger at supports")
    a, b = result.config.section()
    ax.axvspan(a, b, color="0.9", zorder=0)
    ax.set_xlabel("position along the line [m]")
    ax.set_ylabel("lateral contact position [mm] (+ right)")
    ax.legend(fontsize=7, loc="upper right")
    ax.set_title(f"{result.config.name}: where the wire runs on the strips (grey: analysis section)")
    fig.tight_layout()
    return fig


def strip_use_figure(summary: dict):
    """Contact time and ∫F·v dt per lateral bin, per strip."""
    import matplotlib.pyplot as plt

    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    for p in summary["pantographs"]:
        for name, su in p.get("lateral", {}).get("strip_use", {}).items():
            e = np.asarray(su["bin_edges_m"]) * 1e3
            mid, w = 0.5 * (e[:-1] + e[1:]), np.diff(e)
            a1.bar(mid, su["contact_time_s"], width=w, alpha=0.6, label=f"{p['name']} / {name}")
            a2.bar(mid, su["force_sliding_distance_Nm"], width=w, alpha=0.6)
        lat = p.get("lateral", {})
        for ax in (a1, a2):
            for v, style in ((lat.get("strip_half_length_m"), "--"), (lat.get("bow_half_width_m"), ":")):
                if v is not None:
                    ax.axvline(v * 1e3, color="k", ls=style, lw=0.8)
                    ax.axvline(-v * 1e3, color="k", ls=style, lw=0.8)
    a1.set_ylabel("contact time [s]")
    a2.set_ylabel("∫F·v dt [N·m]")
    a2.set_xlabel("lateral position on the strip [mm] (dashed: strip ends, dotted: horn tips)")
    a1.legend(fontsize=7)
    a1.set_title("strip use over the analysis section (∫F·v dt: wear proxy)")
    fig.tight_layout()
    return fig
