"""The shipped switch map's figures from a finished run (``map.json``): the limit angles per
pantograph, vertical incidence and landing height, and the limit's convergence in the angle step
(the map's 1 deg step against every other angle of it, a 2 deg step), and its picture.

    pantocat switch-map studies/switch-map.yaml --out runs/switch-map --workers 2
    python docs/scripts/switch_map_full.py runs/switch-map docs/img [studies/switch-map.yaml]

With the map file, a map still running (or stopped) is read from its finished case folders (no
case is run): its ``map.json`` is written only at the end.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

from pantocat.config.switch import load_switch_map
from pantocat.post.output import save_figure
from pantocat.post.switch_plots import map_figure
from pantocat.studies import switch_map as sm


def bracket(rows: list[dict], angles: set[float]) -> tuple[float | None, float | None]:
    """(largest straddled angle below the smallest guided one, that guided angle) over ``angles``."""
    rs = [r for r in rows if round(r["horizontal_deg"], 6) in angles]
    guided = [r["horizontal_deg"] for r in rs if r["outcome"] == "guided"]
    below = [r["horizontal_deg"] for r in rs if r["outcome"] == "straddled" and (not guided or r["horizontal_deg"] < min(guided))]
    return (max(below) if below else None), (min(guided) if guided else None)


def convergence(result: dict) -> list[dict]:
    """Per group: the limit (bracket midpoint) at the map's step and at twice it (every other angle
    from the smallest, on the map's uniform 1 deg part)."""
    groups: dict[tuple, list[dict]] = {}
    for r in result["cases"]:
        groups.setdefault((r["pantograph"], r["vertical_deg"], r["landing_height_m"]), []).append(r)
    out = []
    for (pan, gamma, h), rows in sorted(groups.items()):
        angles = sorted({round(r["horizontal_deg"], 6) for r in rows})
        step = min(b - a for a, b in zip(angles, angles[1:]))
        uniform = [angles[0]]
        for a in angles[1:]:   # the evenly stepped angles from the smallest (4-10 deg of 4-10 and 12 deg)
            if abs(a - uniform[-1] - step) > 1e-9:
                break
            uniform.append(a)
        fine, coarse = bracket(rows, set(uniform)), bracket(rows, set(uniform[::2]))
        mid = [None if None in b else (b[0] + b[1]) / 2 for b in (fine, coarse)]
        out.append({"pantograph": pan, "vertical_deg": gamma, "landing_height_m": h, "step_deg": step,
                    "bracket_fine": fine, "bracket_coarse": coarse, "limit_fine_deg": mid[0], "limit_coarse_deg": mid[1],
                    "moved_deg": None if None in mid else abs(mid[0] - mid[1])})
    return out


def finished(map_file: str, folder: str) -> dict:
    """``map.json``'s content from the finished case folders of a map (cases and limits)."""
    m = load_switch_map(map_file)
    rows = []
    for i, case in enumerate(sm.map_cases_of(m)):
        where = Path(folder) / f"{i:03d}-{case.name}"
        summary = sm.cached_case(case, where)
        if summary is not None:
            rows.append(sm._row(case, where, summary, True))
    return {"map": m.name, "file": m.file, "cases": rows, "limits": sm.limits(rows, m)}


def main(folder: str, img: str, map_file: str | None = None) -> None:
    result = finished(map_file, folder) if map_file else json.loads((Path(folder) / "map.json").read_text())
    walls = [r["wall_time_s"] for r in result["cases"]]
    print(f"{len(result['cases'])} cases, {sum(r['resumed'] for r in result['cases'])} read back; case wall times "
          f"{min(walls):.0f}-{max(walls):.0f} s (sum {sum(walls):.0f} s)")
    for lim in sorted(result["limits"], key=lambda q: (q["pantograph"], q["vertical_deg"], q["landing_height_m"])):
        print(f"{lim['pantograph']:9s} {lim['vertical_deg']:g} deg {lim['landing_height_m']:g} m: straddled up to "
              f"{lim['straddled_up_to_deg']}, guided from {lim['guided_from_deg']}, limit {lim['limit_deg']}, geometric "
              f"{lim['geometric_limit_deg']:.2f}, monotonic {lim['monotonic']}")
    for c in convergence(result):
        print(f"{c['pantograph']:9s} {c['vertical_deg']:g} deg {c['landing_height_m']:g} m: step {c['step_deg']:g} deg "
              f"bracket {c['bracket_fine']} limit {c['limit_fine_deg']}; step {2 * c['step_deg']:g} deg bracket "
              f"{c['bracket_coarse']} limit {c['limit_coarse_deg']}; moved {c['moved_deg']}")
    print("wrote", save_figure(map_figure(result), Path(img) / "switch-map-full.png"))


if __name__ == "__main__":
    main(*sys.argv[1:4])
