"""A crossed switch on a full catenary (``main_wire: {model: catenary}``): the force peak at the
crossing, against the same pass without the turnout wire (the hard spot), and the uplift of both
wires there (``summary.json``, block ``crossing``).

The crossing zone is where the turnout wire's chord lies between the horn tips: the train positions
x with |z_t(x)| < bow_width / 2, z_t(x) = z_c + s (x_c - x) tan(beta) (``SwitchLine.turnout_at``).
The contact force of a strip is the main wire's plus the turnout wire's on all its surfaces.
"""
from __future__ import annotations

import math

import numpy as np

from ..config.switch import SwitchStudy
from ..solver.result import RunResult

AT_CROSSING = 1.0   # m either side of the crossing: "the force peak at the crossing" (14 ms at 250 km/h)


def crossing_zone(study: SwitchStudy, lateral_at_crossing: float) -> tuple[float, float]:
    """Train positions (m) between which the turnout wire's chord lies between the horn tips."""
    line = study.line
    half, t = study.pantograph.horn_profile.bow_width / 2, math.tan(line.horizontal_incidence)
    # z_t = z_c + s d tan(beta), d = x_c - x: |z_t| < half for s d tan(beta) between -half - z_c and half - z_c
    d = sorted((line.side * (-half - lateral_at_crossing) / t, line.side * (half - lateral_at_crossing) / t))
    x_c = line.crossing_x
    return x_c - d[1], x_c - d[0]


def _forces(result: RunResult, series: dict | None) -> tuple[np.ndarray, np.ndarray]:
    """(train position, total contact force per strip (time, strip)) of a run; with the switch's
    series, the turnout wire's vertical force on each strip's surfaces added at its times."""
    x = result.positions["pantograph"]
    main = np.column_stack([s.force for s in result.strips])
    if series is None:
        return x, main
    t = series["t"] - result.config.solver.time_step   # a pre-step record: the state of the step before
    total = np.column_stack([np.interp(t, result.time, main[:, j]) for j in range(main.shape[1])])
    for j, s in enumerate(result.strips):
        for key in series:
            if key.startswith(f"turnout/{s.strip}/") and key.endswith(":force"):
                total[:, j] += series[key][:, 1]
    return np.interp(t, result.time, x), total


def _peak(x: np.ndarray, force: np.ndarray, zone: tuple[float, float]) -> dict:
    inside = (x >= zone[0]) & (x <= zone[1])
    f = np.max(force, axis=1)
    i = int(np.flatnonzero(inside)[np.argmax(f[inside])])
    return {"peak_N": float(f[i]), "at_m": float(x[i])}


def _uplift(probe: dict, key: str, y0: float | None = None) -> dict:
    """The largest rise of a wire at the crossing above ``y0`` (default: its height at the start)."""
    y = probe[key]
    y0 = y[0] if y0 is None else y0
    i = int(np.argmax(y))
    return {"max_mm": 1e3 * float(y[i] - y0), "time_s": float(probe["t"][i])}


def crossing_block(study: SwitchStudy, run: tuple[RunResult, dict], series: dict,
                   reference: tuple[RunResult, dict]) -> dict:
    """The ``crossing`` block of the summary: the force peaks at the crossing (within
    :data:`AT_CROSSING`) and in the whole crossing zone, with and without the turnout wire, and
    both wires' uplift at the crossing."""
    (result, data), (ref, ref_data) = run, reference
    zone, x_c = crossing_zone(study, data["main_lateral_m"]), study.line.crossing_x
    at = (x_c - AT_CROSSING, x_c + AT_CROSSING)
    forces, ref_forces = _forces(result, series), _forces(ref, None)
    with_turnout, without = _peak(*forces, at), _peak(*ref_forces, at)
    zone_peak, zone_ref = _peak(*forces, zone), _peak(*ref_forces, zone)
    return {
        "crossing_at_m": x_c,
        "main_wire_at_crossing": {"height_m": data["main_height_m"], "lateral_m": data["main_lateral_m"]},
        "peak_contact_force_N": with_turnout["peak_N"],
        "peak_at_m": with_turnout["at_m"],
        "peak_without_turnout_N": without["peak_N"],
        "peak_without_turnout_at_m": without["at_m"],
        "hard_spot_increase_N": with_turnout["peak_N"] - without["peak_N"],
        "hard_spot_increase_percent": 100.0 * (with_turnout["peak_N"] / without["peak_N"] - 1.0),
        "window_m": [at[0], at[1]],
        "zone_m": [float(zone[0]), float(zone[1])],
        "zone_peak_N": zone_peak["peak_N"], "zone_peak_at_m": zone_peak["at_m"],
        "zone_peak_without_turnout_N": zone_ref["peak_N"], "zone_peak_without_turnout_at_m": zone_ref["at_m"],
        # the main wire above its static height without the pantograph, the turnout wire above its chord
        "main_wire_uplift_at_crossing": _uplift(data["probe"], "main_y", data["main_height_m"]),
        "turnout_wire_uplift_at_crossing": _uplift(data["probe"], "turnout_y"),
        "main_wire_uplift_without_turnout": _uplift(ref_data["probe"], "main_y", data["main_height_m"]),
        "wall_time_s": {"with_turnout": float(sum(result.wall_time.values())),
                        "without_turnout": float(sum(ref.wall_time.values()))},
    }


def crossing_series(run: tuple[RunResult, dict], series: dict, reference: tuple[RunResult, dict]) -> dict:
    """What the crossing's picture draws: the largest strip force against the train position with
    and without the turnout wire, both wires' heights at the crossing."""
    (x, f), (xr, fr) = _forces(run[0], series), _forces(reference[0], None)
    probe, ref_probe = run[1]["probe"], reference[1]["probe"]
    return {"crossing:x": x, "crossing:force": np.max(f, axis=1), "crossing:reference_x": xr,
            "crossing:reference_force": np.max(fr, axis=1), "crossing:t": probe["t"], "crossing:main_y": probe["main_y"],
            "crossing:turnout_y": probe["turnout_y"], "crossing:reference_t": ref_probe["t"],
            "crossing:reference_main_y": ref_probe["main_y"]}
