"""Run a simulation with the solver its configuration names.

The solvers are declared in :data:`pantocat.config.solvers.SOLVERS` (name, implementation module,
what each accepts); each implementation module provides
``run(cfg, scaffold: RunScaffold, static: StaticSolution | None) -> RunResult``.
"""
from __future__ import annotations

import importlib
from pathlib import Path
from typing import Callable

from ..catenary.statics import StaticSolution
from ..config.simulation import SimulationConfig
from ..config.solvers import SOLVERS, SolverSpec
from ..errors import ConfigError, Problem
from ..pantograph.build_cost import check_bodies
from .cost import available_memory_MiB, check_cost
from .result import RunResult
from .scaffold import RunScaffold


def spec_of(cfg: SimulationConfig) -> SolverSpec:
    return SOLVERS[cfg.solver.mode]


def check(cfg: SimulationConfig) -> None:
    """Refuse, before anything is built or written, a configuration its solver cannot run (one
    changed in Python after loading: the reader already reports these for files)."""
    spec = spec_of(cfg)
    problems = spec.problems(cfg.pantographs, cfg.contact, cfg.solver.wire_model)
    dimension = spec.dimension_problem(cfg.dimensions)
    if dimension is not None:
        problems.append(("mode", dimension))
    if problems:
        raise ConfigError([Problem(cfg.file, f"solver.{key}", message) for key, message in problems])


def simulate(cfg: SimulationConfig, progress: Callable[[float, float], None] | None = None,
             solution_file: str | Path | None = None, static: StaticSolution | None = None,
             force: bool = False) -> RunResult:
    """Run ``cfg`` with its solver. ``progress(t, x_leading)`` is called every few steps;
    ``solution_file``: where the viewer's file goes (solvers that write none ignore it);
    ``static``: a form-found catenary of the same model to start from (left unchanged);
    ``force``: run even if the cost estimate says it would not fit in memory or take days."""
    check(cfg)
    if not force:
        check_cost(cfg)
        for p in cfg.pantographs:  # the flexible bodies' meshes, before Netgen runs
            check_bodies(p.model, available_memory_MiB())
    spec = spec_of(cfg)
    module = importlib.import_module(spec.implementation(cfg.dimensions))
    scaffold = RunScaffold(cfg, progress, solution_file if spec.solution_file else None)
    return module.run(cfg, scaffold, static)
