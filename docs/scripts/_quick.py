"""``--quick``: the docs scripts on a short stretch, so a test can run each end to end (the numbers
in the docs come from the full runs, without ``--quick``)."""
from __future__ import annotations

import sys
from dataclasses import replace

QUICK_DISTANCE = 30.0  # m


def quick_requested() -> bool:
    return "--quick" in sys.argv[1:]


def positional(default: str) -> str:
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    return args[0] if args else default


def shorten(cfg, distance: float = QUICK_DISTANCE, lead_only: bool = True):
    """The same case over ``distance`` (lead pantograph only), analysed over all of it but the start."""
    lead = max(cfg.pantographs, key=lambda p: p.start)
    pantographs = (lead,) if lead_only else cfg.pantographs
    section = (lead.start + 0.2 * distance, lead.start + distance)
    return replace(cfg, pantographs=pantographs, distance=distance, analysis=replace(cfg.analysis, section=section))
