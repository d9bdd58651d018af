"""Pictures of a switch pass and of a switch map, from what ``studies/switch.py`` records
(``series.npz``: every turnout surface where it was each step, the wire's nodes near the bow, the
contacts' forces and gaps, the horn-tip plane clearance) and its ``summary.json``.

- :func:`pass_figure`: the turnout wire's path across the bow in plan (x from the bow's centre,
  lateral z) and side view (looking along the track: lateral z, height y) with the head's outline
  at first contact and at landing (or straddling), the contact force per part, and the clearance
  against time;
- :func:`pass_still`: a ray-traced still (Exudyn's software ray tracer, ``post/render.py``) of the
  head and the wire at one instant, looking along the track;
- :func:`crossing_figure`: a crossed switch on a full catenary: the largest strip force against the
  train position with and without the turnout wire, and both wires' heights at the crossing;
- :func:`map_figure`: guided / straddled per case over horizontal and vertical incidence, one panel
  per pantograph, preload and landing height, with the limit found and the geometric one.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .plots import plt

_OUTCOME = {"guided": ("o", "tab:green"), "straddled": ("x", "tab:red"), "missed": ("s", "0.6"),
            "undecided": ("^", "tab:orange"), "failed": ("*", "k")}


def load_series(folder: str | Path) -> dict[str, np.ndarray]:
    """``series.npz`` with its keys as recorded (``/`` in the part names)."""
    with np.load(Path(folder) / "series.npz") as z:
        return {k.replace(".", "/"): z[k] for k in z.files}


def _surfaces(s: dict) -> list[str]:
    return sorted(k[:-5] for k in s if k.endswith(":tube"))


def _instants(s: dict, summary: dict) -> list[tuple[str, int]]:
    """(label, step) of first contact and of landing, or the tip-plane passage of a straddle."""
    t = s["t"]
    sw = summary["switch"]
    out = []
    for key, label in (("first_contact", "first contact"), ("landing", "landing")):
        if sw.get(key):
            out.append((label, int(np.argmin(np.abs(t - sw[key]["time_s"])))))
    if sw["outcome"] == "straddled" and sw.get("landing") is None:
        tips = [k for k in s if k.startswith("tip:")]
        for k in tips:
            dx = s[k][:, 0]
            ok = np.flatnonzero(np.isfinite(dx[:-1]) & np.isfinite(dx[1:]) & (np.sign(dx[:-1]) != np.sign(dx[1:])))
            if ok.size:
                out.append(("straddling", int(ok[0])))
                break
    return out or [("end", len(t) - 1)]


def _bow_x(s: dict, i: int) -> float:
    """x of the bow's centre at step i: the mean of its strips' centrelines."""
    return float(np.mean([s[f"{n}:tube"][i][:, 0].mean() for n in _surfaces(s) if n.endswith("/strip")]))


def _outline(ax, s: dict, i: int, plan: bool, style: dict) -> None:
    for n in _surfaces(s):
        p = s[f"{n}:tube"][i]
        if plan:
            ax.plot(p[:, 2], p[:, 0] - _bow_x(s, i), **style)
        else:
            ax.plot(p[:, 2], p[:, 1], **style)


def pass_figure(s: dict, summary: dict):
    """Plan and side view of the wire across the bow, forces per part, clearance against time."""
    fig, axes = plt.subplots(2, 2, figsize=(12, 8))
    (plan, side), (force, clear) = axes
    steps = _instants(s, summary)
    colours = ["tab:blue", "tab:purple", "tab:brown"]
    for (label, i), c in zip(steps, colours):
        _outline(plan, s, i, True, {"color": "k", "lw": 2.5, "alpha": 0.5})
        _outline(side, s, i, False, {"color": c, "lw": 2.5, "alpha": 0.6})
        w = s["wire_window"][i]
        plan.plot(w[:, 2], w[:, 0] - _bow_x(s, i), color=c, label=f"wire at {label}, t = {s['t'][i]:.3f} s")
        side.plot(w[:, 2], w[:, 1], ".", ms=3, color=c, label=f"{label}")
    # the wire's point in the bow's plane over the whole pass: its path across the head
    path = np.array([_at_x(w, x) for w, x in zip(s["wire_window"], s["x"])])
    side.plot(path[:, 2], path[:, 1], color="0.3", lw=1, label="wire in the bow's plane, whole pass")
    plan.set(xlabel="lateral z [m]", ylabel="along the track from the bow [m]", title="plan view")
    side.set(xlabel="lateral z [m]", ylabel="height above the static strip top [m]",
             title="side view, looking along the track")
    plan.legend(loc="best"), side.legend(loc="best")
    for n in _surfaces(s):
        if np.any(s[f"{n}:normal"] > 0):
            force.plot(s["t"], s[f"{n}:normal"], label=n.split("/", 1)[1])
    for n in sorted({k[:-7] for k in s if k.startswith("main/") and k.endswith(":normal")}):
        force.plot(s["t"], s[f"{n}:normal"], ls="--", label=n)
    force.set(xlabel="time [s]", ylabel="normal force on the wire [N]", title="contact force per part")
    force.legend(loc="best")
    for k in sorted(k for k in s if k.startswith("tip:")):
        ok = np.isfinite(s[k][:, 1]) & (np.abs(s[k][:, 0]) < 1.0)   # the wire passes that tip near the bow
        if ok.any():
            clear.plot(s["t"][ok], 1e3 * s[k][ok, 1], label=f"{k[4:]}: wire underside above the tip's underside")
    for n in _surfaces(s):
        if "/horn_" in n:
            if np.nanmin(s[f"{n}:gap"]) < 0.1:
                clear.plot(s["t"], 1e3 * np.clip(s[f"{n}:gap"], None, 0.1), lw=0.8, label=f"{n.split('/', 1)[1]}: gap")
    clear.axhline(0.0, color="k", lw=0.8)
    clear.set(xlabel="time [s]", ylabel="clearance [mm]", title="clearance against time")
    clear.legend(loc="best")
    sw = summary["switch"]
    fig.suptitle(f"{summary['name']}: {sw['outcome']}")
    fig.tight_layout()
    return fig


def _at_x(window: np.ndarray, x: float) -> np.ndarray:
    """The wire's point at x (linear between the recorded nodes)."""
    xs = window[:, 0]
    return np.array([x, np.interp(x, xs, window[:, 1]), np.interp(x, xs, window[:, 2])])


def pass_still(s: dict, summary: dict, i: int, label: str, path: str | Path, size=(960, 540)) -> Path:
    """A ray-traced still at step ``i``, looking along the track (drawn x: lateral z, drawn y:
    height, depth: along the track): the head's surfaces as tubes, the turnout wire near the bow."""
    import exudyn.graphics as gr

    from .render import Camera, ExudynRayTracer, caption, save_png

    g = []
    for n in _surfaces(s):
        p, r = s[f"{n}:tube"][i], (0.012 if "/horn_" in n else 0.02)
        for a, b in zip(p[:-1], p[1:]):
            pa, pb = _drawn(a, s["x"][i]), _drawn(b, s["x"][i])
            g.append(gr.Cylinder(pAxis=pa, vAxis=list(np.subtract(pb, pa)), radius=r, color=[0.25, 0.25, 0.3, 1.0],
                                 nTiles=12))
    w = s["wire_window"][i]
    g.append(gr.Lines([_drawn(q, s["x"][i]) for q in w], color=[0.85, 0.1, 0.1, 1.0]))
    for q in w[::2]:
        g.append(gr.Sphere(point=_drawn(q, s["x"][i]), radius=0.006, color=[0.85, 0.1, 0.1, 1.0], nTiles=8))
    cam = Camera(0.0, -0.1, 0.65, *size)
    rt = ExudynRayTracer(*size)
    img = rt.image(g, cam)
    sw = summary["switch"]
    img = caption(img, [summary["name"], f"{label}: t = {s['t'][i]:.3f} s, bow at x = {s['x'][i]:.2f} m; "
                                          f"outcome {sw['outcome']}", "looking along the track, true scale"])
    save_png(img, Path(path))
    return Path(path)


def _drawn(p: np.ndarray, x_bow: float) -> list[float]:
    return [float(p[2]), float(p[1]), float(x_bow - p[0])]


def pass_pictures(folder: str | Path, out: str | Path | None = None) -> list[Path]:
    """``switch.png`` and one still per instant (first contact, landing or straddling) of a pass folder."""
    import json

    from .output import save_figure

    folder = Path(folder)
    out = Path(out or folder)
    s = load_series(folder)
    summary = json.loads((folder / "summary.json").read_text())
    paths = [save_figure(pass_figure(s, summary), out / "switch.png")]
    if "crossing" in summary:
        paths.append(save_figure(crossing_figure(s, summary), out / "crossing.png"))
    for label, i in _instants(s, summary):
        paths.append(pass_still(s, summary, i, label, out / f"still_{label.replace(' ', '_')}.png"))
    plt.close("all")
    return paths


def crossing_figure(s: dict, summary: dict):
    """The hard spot of a crossed switch: contact force against the train position with and without
    the turnout wire (the crossing and its zone marked), and the heights at the crossing."""
    c = summary["crossing"]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8.0, 6.4), sharex=True)
    top.plot(s["crossing:reference_x"], s["crossing:reference_force"], color="0.55", lw=1.0, label="without the turnout wire")
    top.plot(s["crossing:x"], s["crossing:force"], color="tab:blue", lw=1.0, label="with the turnout wire")
    top.axvspan(*c["zone_m"], color="tab:orange", alpha=0.08, label="turnout wire between the horn tips")
    for ax in (top, bottom):
        ax.axvline(c["crossing_at_m"], color="k", ls="--", lw=0.8)
    top.plot([c["peak_at_m"]], [c["peak_contact_force_N"]], "v", color="tab:blue")
    top.set_ylabel("contact force (largest strip), N")
    top.set_title(f"{summary['name']}\npeak at the crossing {c['peak_contact_force_N']:.0f} N "
                  f"(without the turnout wire {c['peak_without_turnout_N']:.0f} N)", fontsize=9)
    top.legend(fontsize=8)
    x0, v = summary["start_m"], summary["speed_kmh"] / 3.6
    y0 = c["main_wire_at_crossing"]["height_m"]
    for key, t, label, style in (("crossing:main_y", "crossing:t", "main wire", "tab:blue"),
                                 ("crossing:turnout_y", "crossing:t", "turnout wire", "tab:red"),
                                 ("crossing:reference_main_y", "crossing:reference_t", "main wire without the turnout",
                                  "0.55")):
        bottom.plot(x0 + v * s[t], 1e3 * (s[key] - y0), color=style, lw=1.0, label=label)
    bottom.set_ylabel("height at the crossing above\nthe main wire's static, mm")
    bottom.set_xlabel("train position x, m")
    bottom.legend(fontsize=8)
    fig.tight_layout()
    return fig


def map_figure(result: dict):
    """Outcome per case over (horizontal, vertical incidence), a panel per (pantograph, preload,
    landing height); the limit found (bar: its bracket) and the geometric one (dashed)."""
    rows = result["cases"]
    panels = sorted({(r["pantograph"], r["preload_N"] or 0.0, r["landing_height_m"]) for r in rows},
                    key=lambda k: (k[0], k[1], k[2]))
    cols = len({k[2] for k in panels})
    nrows = -(-len(panels) // cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(5.2 * cols, 3.8 * nrows), squeeze=False)
    for ax, (pan, preload, h) in zip(axes.flat, panels):
        mine = [r for r in rows if r["pantograph"] == pan and (r["preload_N"] or 0.0) == preload
                and r["landing_height_m"] == h]
        for outcome, (m, c) in _OUTCOME.items():
            pts = [(r["horizontal_deg"], r["vertical_deg"]) for r in mine if r["outcome"] == outcome]
            if pts:
                ax.scatter(*zip(*pts), marker=m, color=c, s=50, label=outcome)
        lims = sorted((lim for lim in result["limits"] if lim["pantograph"] == pan and
                       (lim["preload_N"] or 0.0) == preload and lim["landing_height_m"] == h),
                      key=lambda lim: lim["vertical_deg"])
        for lim in lims:
            if lim["limit_deg"] is not None:
                ax.errorbar(lim["limit_deg"], lim["vertical_deg"], xerr=(lim["guided_from_deg"] -
                            lim["straddled_up_to_deg"]) / 2, color="k", capsize=3)
        ax.plot([lim["geometric_limit_deg"] for lim in lims], [lim["vertical_deg"] for lim in lims], "k--", lw=0.8,
                label="geometric limit (chord at the tip)")
        pre = f", preload {preload:g} N" if preload else ""
        ax.set(xlabel="horizontal incidence [deg]", ylabel="vertical incidence [deg]",
               title=f"{pan}{pre}, landing {h:g} m")
        ax.legend(loc="best", fontsize=8)
    for ax in list(axes.flat)[len(panels):]:
        ax.set_visible(False)
    fig.suptitle(result["map"])
    fig.tight_layout()
    return fig
