"""Holding a pantograph's mean contact force at a target, as a test engineer sets a pantograph
before a run: ``pantographs: - {..., mean_force: 157 N}`` in a simulation file.

The mean contact force of a run is its static force plus the aerodynamic uplift plus whatever the
dynamics add: nothing for a linear chain (the lumped models), a few newtons for a multibody
pantograph whose base damper is harder when lowering than when raising (its mean torque over an
oscillation is not zero; ``docs/head-suspension.md`` shows the offset vanish with a symmetric
damper). So the static uplift that gives a mean force is found by running: a first run with the
model's own static uplift, then secant steps on the static uplift (the first slope from the
model's force balance, ``pantograph.mean_contact_force``) until every held pantograph's mean
is within :data:`TOLERANCE` of its target, at most :data:`MAX_RUNS` runs. The runs and the final
static uplift are in the summary (``mean_force_hold``); the configuration compared when a study
resumes is the one written, with its target, not the trimmed one.
"""
from __future__ import annotations

import dataclasses
from typing import Callable

from ..config.simulation import SimulationConfig
from ..errors import SolverError
from ..pantograph import mean_contact_force
from ..post.summary import pantograph_statistics
from ..solver.result import RunResult

TOLERANCE = 0.0025   # relative: a quarter of the 1 % the head-suspension studies ask for
MAX_RUNS = 4


def held(cfg: SimulationConfig) -> dict[str, float]:
    """Target mean force (N) per held pantograph."""
    return {p.name: p.mean_force for p in cfg.pantographs if p.mean_force is not None}


def with_uplifts(cfg: SimulationConfig, uplifts: dict[str, float]) -> SimulationConfig:
    """The configuration with these static uplifts (N) on the named pantographs' models."""
    placements = [dataclasses.replace(p, model=dataclasses.replace(p.model, static_uplift=uplifts[p.name]))
                  if p.name in uplifts else p for p in cfg.pantographs]
    return cfg.with_changes(pantographs=tuple(placements))


def mean_force(result: RunResult, name: str) -> float:
    """The mean a summary reports for this pantograph (N)."""
    return float(pantograph_statistics(result, name).mean_N)


def _force_balance_slope(cfg: SimulationConfig, name: str, uplift: float) -> float:
    """d(mean force)/d(static uplift) of the model's own force balance (1 for a lumped chain)."""
    p = next(p for p in cfg.pantographs if p.name == name)
    f0 = mean_contact_force(dataclasses.replace(p.model, static_uplift=uplift), cfg.speed)
    f1 = mean_contact_force(dataclasses.replace(p.model, static_uplift=uplift + 1.0), cfg.speed)
    return f1 - f0


def trim_static_uplift(targets: dict[str, float], uplift: dict[str, float],
                       means_of: Callable[[dict[str, float]], dict[str, float]],
                       first_slope: Callable[[str, float], float]) -> dict[str, list[tuple[float, float]]]:
    """Secant iteration on the static uplifts (N) until every mean (``means_of(uplifts)``, one run)
    is within :data:`TOLERANCE` of its target; (static uplift, mean) per run and pantograph."""
    uplift = dict(uplift)
    history = {n: [] for n in targets}
    for _ in range(MAX_RUNS):
        means = means_of(dict(uplift))
        for n in targets:
            history[n].append((uplift[n], means[n]))
        if all(abs(means[n] - targets[n]) <= TOLERANCE * targets[n] for n in targets):
            break
        for n in targets:
            (s1, f1), prev = history[n][-1], history[n][:-1]
            slope = (f1 - prev[-1][1]) / (s1 - prev[-1][0]) if prev and s1 != prev[-1][0] else first_slope(n, s1)
            if slope <= 0.0:
                raise SolverError(f"holding pantograph '{n}' at {targets[n]:.1f} N: its mean force does not rise "
                                  f"with the static uplift (runs: {history[n]}); remove 'mean_force'")
            uplift[n] = s1 + (targets[n] - f1) / slope
    return history


def hold_mean_force(cfg: SimulationConfig, run: Callable[[SimulationConfig], RunResult]) -> RunResult:
    """Run ``cfg`` (by ``run``) with each held pantograph's static uplift trimmed to its target mean."""
    targets = held(cfg)
    if not targets:
        return run(cfg)
    last: list[RunResult] = []

    def means_of(uplifts: dict[str, float]) -> dict[str, float]:
        last[:] = [run(with_uplifts(cfg, uplifts))]
        return {n: mean_force(last[0], n) for n in targets}

    models = {p.name: p.model for p in cfg.pantographs}
    history = trim_static_uplift(targets, {n: models[n].static_uplift for n in targets}, means_of,
                                 lambda n, s: _force_balance_slope(cfg, n, s))
    result = last[0]
    result.info["mean_force_hold"] = {
        n: {"target_N": targets[n], "static_uplift_N": float(history[n][-1][0]), "mean_N": history[n][-1][1],
            "within_tolerance": abs(history[n][-1][1] - targets[n]) <= TOLERANCE * targets[n],
            "runs": [{"static_uplift_N": float(s), "mean_N": f} for s, f in history[n]]} for n in targets}
    return result
