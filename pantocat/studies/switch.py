"""The switch study: one pass of a pantograph under a turnout wire, and what happened.

Outcome (``summary.json``, block ``switch``):
- ``guided``: after touching the head, the turnout wire reached the top of a strip from above
  (its point nearest the strip in the strip's plane, inside the working length, above the strip);
- ``straddled``: before that it passed the horn-tip plane below the tip's underside, or got under a
  strip (a strip contact whose normal points down): the bow would carry it off;
- ``missed``: no contact at all; ``undecided``: it touched, but the run ended before it landed.
``min_horn_clearance_mm``: where the wire passes the horn-tip plane (the lateral plane of the tip,
at the instant the wire's point in that plane is at the bow's x), the signed height of the wire's
underside above the tip's underside: negative, the wire passes below the tip. A straddle can
have no force signature (the wire passes under the tip without touching it): clearance decides.
Nothing lost silently: an interpenetration deeper than the surface's radius and a wire leaving all
surfaces after landing are listed with time and position (``warnings``).
"""
from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from ..config.switch import SwitchStudy
from ..post.output import write_json
from ..solver import crossing, switch as solver
from .switch_crossing import crossing_block, crossing_series


WINDOW = 20   # wire nodes each side of the bow recorded for the pictures (2.5 m at 0.125 m elements)


class Recorder:
    """Every contact and the tip-plane passage of the turnout wire, each step."""

    def __init__(self, study: SwitchStudy):
        self.study = study
        self.rows: dict[str, list] = {"t": [], "x": [], "strip_y": []}
        self.tips: dict[str, list] = {}
        self.names: list[str] = []

    def __call__(self, system, t: float) -> None:
        if not self.names:
            self.names = [c.name for c in system.contacts]
            for n in self.names:
                for k in ("force", "normal", "gap", "wire", "centre", "normal_dir"):
                    self.rows[f"{n}:{k}"] = []
        f0 = system.frames[0]
        origin, _ = f0.origin(system.mbs, t)
        self.rows["t"].append(t), self.rows["x"].append(origin[0])
        self.rows["strip_y"].append([f.origin(system.mbs, t)[0][1] for f in system.frames])
        for c in system.contacts:
            w = c.now.where  # as the last converged step left it (pre-step: the bow already at the step's end)
            self.rows[f"{c.name}:force"].append(c.now.force)
            self.rows[f"{c.name}:normal"].append(c.now.normal_force)
            self.rows[f"{c.name}:gap"].append(c.now.gap)
            self.rows[f"{c.name}:wire"].append(w.wire if w is not None else np.full(3, np.nan))
            self.rows[f"{c.name}:centre"].append(w.centre if w is not None else np.full(3, np.nan))
            self.rows[f"{c.name}:normal_dir"].append(w.normal if w is not None else np.full(3, np.nan))
        self._tip_planes(system, t)
        self._pictures(system, t, origin[0])

    def _tip_planes(self, system, t: float) -> None:
        """Each horn's tip plane (the lateral plane of its tip, whether the horn rides on a strip or
        on the bow): where the wire passes it, its x from the tip's and its underside's height
        above the tip's underside."""
        for c in system.contacts:
            if "/horn_" not in c.name or not c.name.startswith("turnout/"):
                continue
            tube = c.frame.place(c.surface, system.mbs, t)[0]
            tip = max(tube.points, key=lambda p: abs(p[2]))
            hit = wire_at_lateral(system, tip[2])
            row = [np.nan, np.nan] if hit is None else [hit[0] - tip[0],
                                                         hit[1] - system.wire.radius - (tip[1] - tube.radius)]
            self.tips.setdefault(c.name.split("/", 1)[1], []).append(row)

    def _pictures(self, system, t: float, x_bow: float) -> None:
        """What the plots and stills draw: each turnout surface where it is now, and the wire's
        nodes within WINDOW of the bow (positions)."""
        for c in system.contacts:
            if c.name.startswith("turnout/"):
                self.rows.setdefault(f"{c.name}:tube", []).append(np.asarray(c.frame.place(c.surface, system.mbs, t)[0].points))
        q = system.wire.state(system.mbs)[0][:, :3]
        i = int(np.clip(np.searchsorted(q[:, 0], x_bow), WINDOW, len(q) - WINDOW - 1))
        self.rows.setdefault("wire_window", []).append(q[i - WINDOW:i + WINDOW + 1])

    def arrays(self) -> dict[str, np.ndarray]:
        out = {k: np.asarray(v, float) for k, v in self.rows.items()}
        out.update({f"tip:{k}": np.asarray(v, float) for k, v in self.tips.items()})
        return out


def wire_at_lateral(system, z: float) -> tuple[float, float] | None:
    """(x, y) of the turnout wire where it first passes the lateral position z (m), or None."""
    wire, mbs = system.wire, system.mbs
    state = wire.state(mbs)
    side = np.sign(state[0][:, 2] - z)
    cross = np.flatnonzero(side[:-1] * side[1:] <= 0)
    if not cross.size:
        return None
    seg = wire.segment(mbs, int(cross[0]), state)[0]
    za, zb = seg.r0[2] - z, seg.r1[2] - z
    xi = za / (za - zb) if za != zb else 0.5
    for _ in range(6):  # Newton on z(xi) = z from the chord's guess
        p, dp, _ = seg.at(xi)
        xi = min(1.0, max(0.0, xi - (p[2] - z) / dp[2])) if dp[2] else xi
    p = seg.at(xi)[0]
    return float(p[0]), float(p[1])


def _first(mask: np.ndarray) -> int | None:
    idx = np.flatnonzero(mask)
    return int(idx[0]) if idx.size else None


def _clearance(s: dict, name: str, before: int | None) -> float | None:
    """Signed clearance (m) at the tip-plane passage of horn ``name`` before step ``before``."""
    dx, c = s[f"tip:{name}"][:before, 0], s[f"tip:{name}"][:before, 1]
    ok = np.isfinite(dx)
    cross = np.flatnonzero(ok[:-1] & ok[1:] & (np.sign(dx[:-1]) != np.sign(dx[1:])))
    if not cross.size:
        return None
    i = int(cross[0])
    w = dx[i] / (dx[i] - dx[i + 1])
    return float(c[i] + w * (c[i + 1] - c[i]))


def _part(s: dict, name: str, i: int) -> dict:
    wire, centre = s[f"{name}:wire"][i], s[f"{name}:centre"][i]
    return {"part": name.split("/", 1)[1], "time_s": float(s["t"][i]), "train_position_m": float(s["x"][i]),
            "lateral_m": float(wire[2]), "height_above_strip_mm": 1e3 * float(wire[1] - s["strip_y"][i][0]),
            "surface_point_m": [float(v) for v in centre]}


def outcome(s: dict, study: SwitchStudy) -> dict:
    """The ``switch`` block of the summary from the recorded series."""
    turnout = [n for n in _names(s) if n.startswith("turnout/")]
    strips = [n for n in turnout if n.endswith("/strip")]
    horns = [n for n in turnout if "/horn_" in n]
    half = min(p.length for p in study.pantograph.strips) / 2
    touching = np.any([s[f"{n}:normal"] > 0 for n in turnout], axis=0)
    first = _first(touching)

    touched = np.cumsum(touching) > 0

    def on_top(n):  # after a contact, the wire over a strip inside its working length, from above
        return touched & (s[f"{n}:normal_dir"][:, 1] > 0.7) & (np.abs(s[f"{n}:wire"][:, 2]) < half) & \
            (np.abs(s[f"{n}:wire"][:, 0] - s[f"{n}:centre"][:, 0]) < 0.05)

    def under(n):   # the wire below a strip, within its length
        return (s[f"{n}:normal_dir"][:, 1] < 0) & (np.abs(s[f"{n}:wire"][:, 2]) < half) & (s[f"{n}:gap"] < 0.05)
    land = [(_first(on_top(n)), n) for n in strips]
    land = min(((i, n) for i, n in land if i is not None), default=(None, None))
    below = [_first(under(n)[:land[0]]) for n in strips]
    clear = {k[4:]: _clearance(s, k[4:], land[0]) for k in s if k.startswith("tip:")}
    passed = [c for c in clear.values() if c is not None]
    straddle = any(b is not None for b in below) or any(c < 0 for c in passed)
    result = "straddled" if straddle else "guided" if land[0] is not None else \
        "missed" if first is None else "undecided"  # touched, but the run ended before a landing
    forces = {n.split("/", 1)[1]: s[f"{n}:force"] for n in horns}
    return {
        "outcome": result,
        "first_contact": _part(s, _toucher(s, turnout, first), first) if first is not None else None,
        "landing": _part(s, land[1], land[0]) if land[0] is not None else None,
        "min_horn_clearance_mm": 1e3 * min(passed) if passed else None,
        "horn_clearance_mm": {h: (None if c is None else 1e3 * c) for h, c in clear.items()},
        "peak_horn_normal_N": max((float(np.max(s[f"{n}:normal"])) for n in horns), default=0.0),
        "peak_horn_lateral_N": max((float(np.max(np.abs(f[:, 2]))) for f in forces.values()), default=0.0),
        "peak_horn_along_track_N": max((float(np.max(np.abs(f[:, 0]))) for f in forces.values()), default=0.0),
        "peak_strip_normal_N": max(float(np.max(s[f"{n}:normal"])) for n in strips),
        "bow_lowest_mm": 1e3 * float(np.min(s["strip_y"])),
        "warnings": _warnings(s, study, turnout, land[0]),
    }


def _names(s: dict) -> list[str]:
    return sorted({k.split(":")[0] for k in s if k.endswith(":normal")})


def _toucher(s: dict, names: list[str], i: int) -> str:
    return max(names, key=lambda n: s[f"{n}:normal"][i])


def _warnings(s: dict, study: SwitchStudy, turnout: list[str], landed: int | None) -> list[str]:
    out = []
    horns = study.pantograph.horn_profile
    for n in turnout:
        radius = horns.tube_radius if "/horn_" in n else study.strip_end_radius
        deep = _first(-s[f"{n}:gap"] > radius)
        if deep is not None:
            out.append(f"{n}: interpenetration {-1e3 * s[f'{n}:gap'][deep]:.1f} mm deeper than the surface's radius "
                       f"at t = {s['t'][deep]:.4f} s, x = {s['x'][deep]:.3f} m")
    if landed is not None:
        off = _first(~np.any([s[f"{n}:normal"][landed:] > 0 for n in turnout], axis=0))
        if off is not None:
            i = landed + off
            out.append(f"the turnout wire left all contact surfaces at t = {s['t'][i]:.4f} s, x = {s['x'][i]:.3f} m")
    return out


def run_switch(study: SwitchStudy, out: str | Path | None = None, mirror: bool = False,
               extra: dict | None = None) -> dict:
    """One pass; with ``out`` writes ``summary.json`` and ``series.npz`` there (``extra``: more
    keys of the summary, e.g. what a map's case is)."""
    if mirror:
        study = dataclasses.replace(study, line=study.line.mirrored())
    rec = Recorder(study)
    if study.line.on_catenary:   # a crossed switch on a full catenary: the pass and its reference without the turnout
        run, reference = crossing.run(study, rec), crossing.run(study)
        series = rec.arrays()
        more = {"crossing": crossing_block(study, run, series, reference)}
        series.update(crossing_series(run, series, reference))
        w = run[0].wall_time
        info = {"build_s": w["static"] + w["build"], "dynamics_s": w["dynamics"],
                "reference_s": float(sum(reference[0].wall_time.values())), "steps": run[0].steps}
    else:
        info, more = solver.run(study, rec), {}
        series = rec.arrays()
    summary = {"name": study.name, "study": study.file, "speed_kmh": 3.6 * study.speed, "start_m": study.start,
               "mirrored": mirror,
               "time_step_s": study.time_step, "wall_time": info, "switch": outcome(series, study), **more,
               **(extra or {})}
    if out is not None:
        folder = Path(out)
        folder.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(folder / "series.npz", **{k.replace("/", "."): v for k, v in series.items()})
        write_json(folder / "summary.json", summary)   # last: a folder with it is complete
    return summary
