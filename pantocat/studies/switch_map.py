"""The switch map: one switch study over a grid of horizontal and vertical incidence and landing
height, for several pantographs (rigid, flexible) and head-suspension preloads; guided or
straddled per case, and the limit angles.

Each case runs its own pass (``studies/switch.py``) over the stretch where the wire crosses the
head (:func:`stretch`: from the wire 0.05 m outside the horn tips to 0.3 m past its reaching the
strips' ends), in its own folder through the general engine (``studies/engine.py``: in this
process or on Dask, a finished case read back, not run again), after the cost guard
(``solver/switch.py::estimate_time_s`` per case, ``study_cost.refuse_long_study``).

The limit angle of a row (pantograph, preload, vertical incidence, landing height) is the
horizontal incidence where the outcome turns from straddled (small angles: the wire reaches the
horn-tip plane far from the crossing, low) to guided: reported as the bracket between the largest
straddled angle below the smallest guided one and its midpoint. The geometric limit beside it is
where the wire's chord meets the tip plane with its underside exactly at the tip tube's underside,
the bow at rest: the chord is h - dz tan(gamma) / sin(beta) high there (dz = z_tip - z_main), so
sin(beta_g) = dz tan(gamma) / (h + d + 2 r_h - r_w + (P - share) / k) (d: the horn's drop; the last
term: a head-suspension preload P other than the strip's static share lowers the bow; :func:`geometric_limit`).
"""
from __future__ import annotations

import dataclasses
import itertools
import json
import math
from dataclasses import dataclass
from pathlib import Path

from ..config.switch import MAP_STUDY_AXES, SwitchMap, SwitchStudy
from ..errors import ConfigError, Problem, SolverError
from ..post.output import write_json
from ..solver.switch import estimate_time_s
from .engine import CaseKind, map_cases
from .study_cost import refuse_long_study

DEG = math.pi / 180.0
APPROACH_MARGIN = 0.05   # m outside the horn tips where a pass starts (beyond wire and tube radii)
PAST_STRIP_END = 0.3     # m of track past the wire reaching the strip ends where it ends


@dataclass(frozen=True)
class SwitchCase:
    """One pass of a map: its name, what it varies (as written in map.json) and the study."""

    name: str
    parameters: dict
    study: SwitchStudy

    def key(self) -> dict:
        """What makes a finished folder this case's (compared on resume)."""
        s = self.study
        line = {k: getattr(s.line, k) for k in ("horizontal_incidence", "vertical_incidence", "landing_height",
                                                "side", "element_length", "crossing", "line_length")}
        return json.loads(json.dumps({"parameters": self.parameters, "pantograph": s.pantograph.file, "line": line,
                                      "start": s.start, "end": s.end, "time_step": s.time_step,
                                      "preload": _preload_of(s.pantograph)}))


def _preload_of(pantograph) -> list:
    return [getattr(b.suspension, "preload", None) for b in getattr(pantograph, "strip_bodies", ())]


def stretch(study: SwitchStudy) -> tuple[float, float]:
    """(start, end) of the bow's centre (m): the wire from outside the horn tips to past the strips'
    ends, its chord's lateral position z(x) = z_main + s (x_c - x) tan(beta)."""
    line, horns = study.line, study.pantograph.horn_profile
    half = max(p.length for p in study.pantograph.strips) / 2
    main, tan_b = line.main_wire.lateral_position * line.side, math.tan(line.horizontal_incidence)

    def x_at(z: float) -> float:
        return line.crossing - (z - main) / tan_b
    return x_at(horns.bow_width / 2 + APPROACH_MARGIN), x_at(half) + PAST_STRIP_END


def with_preload(pantograph, preload: float | None):
    """The pantograph with every strip's spring box preloaded to ``preload`` (N; None: unchanged)."""
    if preload is None:
        return pantograph
    bodies = getattr(pantograph, "strip_bodies", None)
    if not bodies:
        raise ConfigError([Problem(pantograph.file, "head.strips", "a preload is varied on a multibody "
                                                                   "pantograph's strips (head.strips)")])
    return dataclasses.replace(pantograph, strip_bodies=tuple(
        dataclasses.replace(b, suspension=dataclasses.replace(b.suspension, preload=preload)) for b in bodies))


ANCHOR_OUTSIDE = 1.0     # m: a case's turnout anchor lies at least this far outside the horn tips


def long_enough(line, study: SwitchStudy):
    """The line with the crossing moved on (and the line lengthened by as much) so that the turnout
    wire's first anchor lies ANCHOR_OUTSIDE beyond the horn tips laterally: at a small horizontal
    incidence the wire needs a long approach to come in from outside the bow."""
    reach = study.pantograph.horn_profile.bow_width / 2 + ANCHOR_OUTSIDE - line.main_wire.lateral_position * line.side
    need = reach / math.tan(line.horizontal_incidence)
    if need <= line.crossing:
        return line
    return dataclasses.replace(line, crossing=need, line_length=line.line_length + need - line.crossing)


def _label(axis: str, v: float) -> str:
    if axis.endswith("incidence"):
        return f"{v / DEG:g} deg"
    return f"{v * 1e3:g} ms" if axis == "time_step" else f"{v:g} m"


def map_cases_of(m: SwitchMap) -> list[SwitchCase]:
    """Every combination: pantographs x preloads x the grid's axes."""
    names = [a for a, _ in m.axes]
    out = []
    for (label, pan), preload in itertools.product(m.pantographs, m.preloads):
        model = with_preload(pan, preload)
        for values in itertools.product(*(v for _, v in m.axes)):
            chosen = dict(zip(names, values))
            on_study = {k: v for k, v in chosen.items() if k in MAP_STUDY_AXES}
            line = dataclasses.replace(m.base.line, **{k: v for k, v in chosen.items() if k not in on_study})
            line = long_enough(line, dataclasses.replace(m.base, pantograph=model))
            study = dataclasses.replace(m.base, line=line, pantograph=model, **on_study)
            start, end = stretch(study)
            study = dataclasses.replace(study, start=start, end=end)
            params = {"pantograph": label, "preload_N": preload, **{a: _label(a, v) for a, v in zip(names, values)}}
            name = "-".join([label] + ([f"{preload:g}N"] if preload is not None else []) +
                            [_label(a, v).replace(" ", "") for a, v in zip(names, values)])
            out.append(SwitchCase(name, params, dataclasses.replace(study, name=f"{m.name}: {name}")))
    return out


def cached_case(case: SwitchCase, folder: Path) -> dict | None:
    """The summary of a finished pass of exactly this case in ``folder``, else None."""
    try:
        summary = json.loads((Path(folder) / "summary.json").read_text())
    except (OSError, ValueError):
        return None
    return summary if summary.get("case") == case.key() else None


def run_case(case: SwitchCase, folder, progress=None) -> tuple[dict, bool]:
    """(summary, resumed): the finished pass in ``folder`` or a new one. A pass whose solve fails
    is run once more at half the time step (the horn's impact is what makes a solve fail;
    ``retried_at_time_step_s`` in its summary); failing again, it is a result of the map, not its
    end: outcome ``failed`` with the solver's when and where at both steps, written like any case's
    (read back on resume) and listed in ``map.json``."""
    from .switch import run_switch

    cached = cached_case(case, Path(folder))
    if cached is not None:
        return cached, True
    errors = []
    for step in (case.study.time_step, case.study.time_step / 2):  # a failed solve: once more at half the step
        extra = {"case": case.key(), **({"retried_at_time_step_s": step} if errors else {})}
        try:
            return run_switch(dataclasses.replace(case.study, time_step=step), out=folder, extra=extra), False
        except SolverError as exc:
            errors.append(f"at {step * 1e3:g} ms: {exc}")
    summary = {"name": case.study.name, "case": case.key(), "wall_time": {},
               "switch": {"outcome": "failed", "error": "; ".join(errors), "min_horn_clearance_mm": None,
                          "peak_horn_normal_N": None, "bow_lowest_mm": None}}
    Path(folder).mkdir(parents=True, exist_ok=True)
    write_json(Path(folder) / "summary.json", summary)
    return summary, False


def worker(case: SwitchCase, folder: str) -> tuple[dict, bool]:
    """What a Dask worker runs."""
    import os

    os.environ.setdefault("EXUDYN_SUPPRESS_UI_WINDOW_OPEN", "1")
    return run_case(case, folder)


SWITCH_CASES = CaseKind(cached_case, run_case, worker)


def check_map_cost(m: SwitchMap, cases: list[SwitchCase], workers: int, limit_s: float | None = None) -> float:
    """Refuse a map estimated beyond the study limit before its first case; returns seconds."""
    per_case = sum(estimate_time_s(c.study) for c in cases) / max(1, len(cases))
    kwargs = {} if limit_s is None else {"limit_s": limit_s}
    return refuse_long_study(per_case, len(cases), workers, m.file, "grid",
                             "a coarser turnout_wire.element_length, a longer time_step", **kwargs)


def run_map(m: SwitchMap, out: str | Path, engine=None, limit_s: float | None = None) -> dict:
    """Run every case into ``out/NNN-name``, write and return ``map.json`` (cases and limits)."""
    cases = map_cases_of(m)
    folders = [Path(out) / f"{i:03d}-{c.name}" for i, c in enumerate(cases)]
    todo = [c for c, f in zip(cases, folders) if cached_case(c, f) is None]
    estimate = check_map_cost(m, todo, engine.workers if engine is not None else 1, limit_s) if todo else 0.0
    Path(out).mkdir(parents=True, exist_ok=True)
    results = map_cases(list(zip(cases, folders)), engine, kind=SWITCH_CASES)
    rows = [_row(c, f, s, resumed) for c, f, (s, resumed) in zip(cases, folders, results)]
    result = {"map": m.name, "file": m.file, "estimate_s": estimate, "cases": rows, "limits": limits(rows, m)}
    write_json(Path(out) / "map.json", result)
    return result


def _row(case: SwitchCase, folder: Path, summary: dict, resumed: bool) -> dict:
    sw = summary["switch"]
    line = case.study.line
    return {"name": case.name, "folder": folder.name, "resumed": resumed, **case.parameters,
            "horizontal_deg": line.horizontal_incidence / DEG, "vertical_deg": line.vertical_incidence / DEG,
            "landing_height_m": line.landing_height, "outcome": sw["outcome"], "error": sw.get("error"),
            "time_step_s": summary.get("retried_at_time_step_s", case.study.time_step),
            "min_horn_clearance_mm": sw["min_horn_clearance_mm"], "peak_horn_normal_N": sw["peak_horn_normal_N"],
            "bow_lowest_mm": sw["bow_lowest_mm"], "wall_time_s": sum(summary["wall_time"].get(k, 0.0)
                                                                       for k in ("build_s", "dynamics_s")),
            "geometric_limit_deg": geometric_limit(case.study) / DEG}


def geometric_limit(study: SwitchStudy) -> float:
    """rad: the horizontal incidence at which the wire's chord passes the horn-tip plane with its
    underside exactly at the tip tube's underside, the bow at rest (below it: straddled)."""
    line, horns = study.line, study.pantograph.horn_profile
    dz = horns.bow_width / 2 - line.main_wire.lateral_position * line.side
    # chord height at the tip plane: h - dz tan(gamma) / sin(beta); tip underside: -drop - 2 r_h
    room = line.landing_height + horns.drop + 2 * horns.tube_radius - line.wire_radius + _bow_drop(study)
    ratio = dz * math.tan(line.vertical_incidence) / room if room > 0 else math.inf
    return math.asin(ratio) if ratio < 1 else math.pi / 2


def _bow_drop(study: SwitchStudy) -> float:
    """m the bow (and its horn tips) sits lower under the strips held by the main wire than at a
    preload equal to each strip's static share: (preload - share) / k of its spring box."""
    share = study.line.main_wire.static_force / len(study.pantograph.strips)
    drops = [(b.suspension.preload - share) / b.suspension.stiffness
             for b in getattr(study.pantograph, "strip_bodies", ()) if getattr(b.suspension, "preload", None) is not None]
    return float(sum(drops) / len(drops)) if drops else 0.0


def limits(rows: list[dict], m: SwitchMap) -> list[dict]:
    """Per (pantograph, preload, vertical incidence, landing height): the limit horizontal angle."""
    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        groups.setdefault((r["pantograph"], r["preload_N"], r["vertical_deg"], r["landing_height_m"]), []).append(r)
    out = []
    for (pan, preload, gamma, h), rs in groups.items():
        rs = sorted(rs, key=lambda r: r["horizontal_deg"])
        guided = [r["horizontal_deg"] for r in rs if r["outcome"] == "guided"]
        below = [r["horizontal_deg"] for r in rs if r["outcome"] == "straddled" and (not guided or
                                                                                      r["horizontal_deg"] < min(guided))]
        lo, hi = (max(below) if below else None), (min(guided) if guided else None)
        out.append({"pantograph": pan, "preload_N": preload, "vertical_deg": gamma, "landing_height_m": h,
                    "straddled_up_to_deg": lo, "guided_from_deg": hi,
                    "limit_deg": (lo + hi) / 2 if lo is not None and hi is not None else None,
                    "geometric_limit_deg": rs[0]["geometric_limit_deg"],
                    # above the limit every case guided, or missed: the wire passes over the whole head
                    "monotonic": all(r["outcome"] in ("guided", "missed") for r in rs
                                     if hi is not None and r["horizontal_deg"] >= hi)})
    return out
