"""The cost of a time-domain FRF (``pantocat frf`` of a multibody pantograph), estimated before
the rig is built: per frequency f the rig runs a ramp and settling time (at least a period) and
three fit periods at min(1/(50 f), 2.5 ms) steps (``frf.frf_time_domain``'s defaults), so a very
low frequency or very many of them cost millions of steps. Refused beyond a day by a per-step cost
that errs high (a rigid linkage ~1 ms a step here, a flexible one several: ``SECONDS_PER_STEP``)."""
from __future__ import annotations

import numpy as np

from ..errors import ConfigError, Problem
from ..solver.cost import MAX_RUN_TIME_S

SECONDS_PER_STEP = {"rigid": 2e-3, "flexible": 1e-2}


def frf_steps(frequencies_hz: np.ndarray, settle_time: float = 1.0, fit_periods: int = 3,
              steps_per_period: int = 50, max_step: float = 0.0025) -> int:
    """Time steps of a time-domain FRF over ``frequencies_hz`` (Hz)."""
    total = 0.0
    for f in np.asarray(frequencies_hz, float):
        period = 1.0 / f
        t_end = max(period, 0.5) + max(settle_time, period) + fit_periods * period
        total += t_end / min(period / steps_per_period, max_step)
    return int(total)


def check_frf(model, frequencies_hz: np.ndarray) -> float:
    """Refuse (ConfigError naming the pantograph file and ``--points`` / ``--min-frequency``) a
    time-domain FRF estimated beyond a day; returns the estimated seconds."""
    from .frf import frf_method

    if not frf_method(model).time_domain(model):
        return 0.0  # analytic (a plain chain): costs nothing
    flexible = bool(model.parts_3d_only())
    steps = frf_steps(frequencies_hz)
    seconds = steps * SECONDS_PER_STEP["flexible" if flexible else "rigid"]
    if seconds > MAX_RUN_TIME_S:
        f = np.asarray(frequencies_hz, float)
        raise ConfigError([Problem("command line", "--points / --min-frequency",
                                   f"the FRF of {model.file} over {len(f)} frequencies from {f.min():g} Hz would take "
                                   f"~{steps:,} time steps (~{seconds / 3600:.0f} h): fewer --points or a higher "
                                   "--min-frequency")])
    return seconds
