"""The EN 50367-style assessment of a run (docs/own-line.md): the contact force statistics of each
pantograph in RUN/summary.json against the criteria below, one line per criterion.

    python docs/scripts/en50367_assessment.py RUN_FOLDER

Criteria for AC lines above 200 km/h, as pantocat's documents hold them (the standard's text is not
available to us; check them against your copy before relying on a verdict):
- target mean force Fm(v) = 0.00097 v^2 + 70 N, v in km/h (secondary: shared/reference/en50318.md);
  a run is assessed at its own mean, so hold the target with 'mean_force' in the simulation file;
- standard deviation at most 0.3 Fm (recalled, not confirmed by a source we hold);
- maximum contact force at most 350 N (recalled; as studies/optimise.py's en50367 objective);
- statistical minimum Fm - 3 sigma above 0 N (recalled);
- no loss of contact in the simulation (pantocat's reading of the arcing criterion, assumed).
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

SIGMA_SHARE = 0.3
MAX_N = 350.0
MEAN_TOLERANCE = 0.01   # relative: the mean is held at the target within 1 %


def target_mean_N(speed_kmh: float) -> float:
    return 0.00097 * speed_kmh ** 2 + 70.0


def criteria(stats: dict, speed_kmh: float) -> list[tuple[str, str, bool]]:
    """(criterion, value against its limit, met) for one pantograph's statistics."""
    fm, target = stats["mean_N"], target_mean_N(speed_kmh)
    return [
        ("mean force at the EN 50367 target", f"{fm:.1f} N, target {target:.1f} N +-1 %",
         abs(fm - target) <= MEAN_TOLERANCE * target),
        ("standard deviation <= 0.3 Fm", f"{stats['std_N']:.1f} N <= {SIGMA_SHARE * fm:.1f} N",
         stats["std_N"] <= SIGMA_SHARE * fm),
        ("maximum force <= 350 N", f"{stats['max_N']:.1f} N", stats["max_N"] <= MAX_N),
        ("Fm - 3 sigma > 0 N", f"{stats['stat_min_N']:.1f} N", stats["stat_min_N"] > 0.0),
        ("no loss of contact", f"{stats['contact_loss_pct']:.2f} % of the time", stats["contact_loss_pct"] == 0.0),
    ]


def assessment(summary: dict) -> tuple[str, bool]:
    """The table and whether every criterion is met by every pantograph."""
    v = summary["speed_kmh"]
    lines = [f"{summary['name']}: {v:.0f} km/h, section {summary['analysis_section_m'][0]:g}-"
             f"{summary['analysis_section_m'][1]:g} m, max uplift at supports {summary['uplift_max_mm']:.1f} mm"]
    ok = True
    for p in summary["pantographs"]:
        lines.append(f"  {p['name']}:")
        for name, value, met in criteria(p["stats"], v):
            ok &= met
            lines.append(f"    {'pass' if met else 'FAIL'}  {name:<36} {value}")
    lines.append("all criteria met" if ok else "not every criterion is met")
    return "\n".join(lines), ok


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    text, _ = assessment(json.loads((Path(sys.argv[1]) / "summary.json").read_text()))
    print(text)
