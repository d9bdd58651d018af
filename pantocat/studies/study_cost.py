"""The cost of a whole study, before its first case: run time (cases × the per-case estimate of
``solver/cost.py``, shared by the workers) and disk space (cases × the per-case files of
``post/disk.py``). A study estimated beyond :data:`MAX_STUDY_TIME_S`, or whose files would not fit,
is refused with the estimate and the key that changes it (exit 2, nothing written)."""
from __future__ import annotations

from pathlib import Path
from typing import Sequence

from ..config.simulation import SimulationConfig
from ..errors import ConfigError, Problem, byte_size
from ..post.disk import RESERVE_BYTES, run_bytes
from ..machine import free_bytes
from ..solver.cost import estimate_cost

MAX_STUDY_TIME_S = 7 * 24 * 3600.0  # a study estimated beyond a week is refused


def check_study(cases: Sequence[SimulationConfig], count: int, workers: int, out: str | Path, file: str,
                key: str, disk: bool = True) -> float:
    """Refuse ``count`` cases like ``cases`` (a sample: the mean is taken) on ``workers`` workers
    that would run beyond a week or (``disk``) not fit on the disk of ``out``; returns the estimated
    seconds. ``key``: what the study file changes to run fewer cases (``budget``, ``grid``)."""
    if not cases or count <= 0:
        return 0.0
    per_case = sum(estimate_cost(c).run_time_s for c in cases) / len(cases)
    total = refuse_long_study(per_case, count, workers, file, key,
                              "cheaper ones (solver.mode 'fast', a longer solver.time_step)")
    if not disk:
        return total
    need = sum(run_bytes(c) for c in cases) / len(cases) * count
    free = free_bytes(out)
    if need + RESERVE_BYTES > free:
        raise ConfigError([Problem(file, key, f"{count} cases would write ~{byte_size(need)} into {out}; its file "
                                              f"system has {byte_size(free)} free. Write the statistics only "
                                              "(outputs: {files: statistics}) or run fewer cases")])
    return total


def refuse_long_study(per_case_s: float, count: int, workers: int, file: str, key: str, cheaper: str,
                      limit_s: float = MAX_STUDY_TIME_S) -> float:
    """The estimated wall time (s) of ``count`` cases of ``per_case_s`` on ``workers``; beyond
    ``limit_s`` a ``ConfigError`` naming ``key`` with the estimate and what makes it cheaper."""
    total = per_case_s * count / max(1, workers)
    if total > limit_s:
        limit = "a week" if limit_s == MAX_STUDY_TIME_S else _hours(limit_s)
        raise ConfigError([Problem(file, key, f"{count} cases of ~{_hours(per_case_s)} each on {workers} worker(s) "
                                              f"would take ~{_hours(total)}: more than {limit}. Run fewer "
                                              f"cases ({key}), {cheaper} or on more workers (--scheduler)")])
    return total


def _hours(s: float) -> str:
    return f"{s / 86400:.1f} days" if s >= 2 * 86400 else (f"{s / 3600:.1f} h" if s >= 3600 else f"{s / 60:.1f} min")
