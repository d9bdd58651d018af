"""What a run will cost, estimated before anything is built: coordinates, peak memory, run time;
and the refusal of a run that would not fit in this machine's memory or would run for days.

The estimate is a model of the solvers' measured costs (docs/performance.md), not a promise:
coordinates from the line length and element length (per node and wire as the solver and the
dimensions say: a planar ANCF node 4, a 3D one 6, the fast catenary's 2), memory as a base plus
bytes per coordinate plus the recorded series (plus, for the fast solvers, one S^-1 column per
dropper that goes slack, counted as if all did), run time as a cost per coordinate and step. The
constants are each solver's :class:`~pantocat.config.solvers.SolverCost` in
:data:`~pantocat.config.solvers.SOLVERS`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from ..config.simulation import SimulationConfig
from ..config.solvers import SOLVERS
from ..errors import ConfigError, Problem
from ..machine import MEMORY_SHARE, available_memory_MiB, duration_text, size_text

MAX_RUN_TIME_S = 24 * 3600.0  # a run estimated beyond a day is refused (--force runs it)


@dataclass(frozen=True)
class CostEstimate:
    coordinates: int
    memory_MiB: float
    run_time_s: float
    steps: int

    def text(self) -> str:
        return (f"{self.coordinates:,} coordinates, ~{size_text(self.memory_MiB)} of memory, ~{duration_text(self.run_time_s)} "
                f"of run time ({self.steps:,} steps)")


def estimate_cost(cfg: SimulationConfig) -> CostEstimate:
    """Coordinates, peak memory and run time of ``cfg`` (without building anything)."""
    cat = cfg.catenary
    h = cfg.solver.element_length or cat.element_length
    spec = SOLVERS[cfg.solver.mode]
    cost = spec.cost
    if cfg.dimensions not in cost.coordinates_per_node:
        raise ConfigError([Problem(cfg.file, "solver.mode", spec.dimension_problem(cfg.dimensions)
                                   or f"mode '{spec.name}' has no cost model in {cfg.dimensions}D")])
    per_node = cost.coordinates_per_node[cfg.dimensions]
    nodes = math.ceil(cat.length / h) + 1
    if 0.0 < cat.support_grading < h:  # elements graded from support_grading up to h on both sides of a support
        nodes += 2 * math.ceil(math.log2(h / cat.support_grading)) * (len(cat.span_lengths) + 1)
    wires = 2 if cat.has_messenger else 1
    coordinates = per_node * wires * nodes + 6 * len(cfg.pantographs)
    steps = max(1, round(cfg.duration / cfg.solver.time_step))
    strips = sum(len(p.model.strips) for p in cfg.pantographs)
    recorded = steps * (2 * strips + len(cat.span_lengths) + 2) * 8.0
    memory = cost.base_MiB * 2**20 + coordinates * cost.bytes_per_coordinate + recorded
    if cost.influence_columns and cat.has_messenger:
        droppers = sum(len(d) for d in cat.dropper_positions)
        memory += droppers * coordinates * 8.0 + strips * 6 * coordinates * 8.0
    run_time = steps * (coordinates * cost.s_per_coordinate_step + len(cfg.pantographs) * cost.s_per_pantograph_step)
    return CostEstimate(int(coordinates), memory / 2**20, run_time, int(steps))


def check_cost(cfg: SimulationConfig) -> CostEstimate:
    """Refuse (ConfigError: exit 2, nothing written) a run that would not fit in memory or would run
    for more than a day, naming the estimate and the keys that change it."""
    est = estimate_cost(cfg)
    limit = MEMORY_SHARE * available_memory_MiB()
    problems = []
    h = cfg.solver.element_length or cfg.catenary.element_length
    if est.memory_MiB > limit:
        problems.append(Problem(cfg.file, "solver.element_length",
                                f"the run would need {est.text()}; this machine has ~{size_text(limit)} to spare. "
                                f"Use a longer solver.element_length (now {h:g} m), fewer spans in the catenary "
                                f"file, or mode 'fast'; pantocat run --force runs it anyway"))
    elif est.run_time_s > MAX_RUN_TIME_S:
        key = "solver.time_step" if cfg.solver.time_step < 1e-3 else "distance"
        problems.append(Problem(cfg.file, key,
                                f"the run would take {est.text()}: more than a day. Use a longer solver.time_step "
                                f"(now {cfg.solver.time_step * 1e3:g} ms), a shorter distance (now {cfg.travel():g} m), "
                                f"mode 'fast', or a longer solver.element_length (now {h:g} m); "
                                "pantocat run --force runs it anyway"))
    if problems:
        raise ConfigError(problems)
    return est
