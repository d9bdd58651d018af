"""Run a simulation with the solver its configuration names.

The solvers are declared in :data:`pantocat.config.solvers.SOLVERS` (name, implementation module,
what each accepts). An implementation is a :class:`Solver`: the module named there (imported when a
run asks for it), or an object registered with :func:`register_solver` (a solver from outside the
package).
"""
from __future__ import annotations

import importlib
from pathlib import Path
from typing import Callable, Protocol

from ..catenary.statics import StaticSolution
from ..config.simulation import SimulationConfig
from ..config.solvers import SOLVERS, SolverSpec
from ..errors import ConfigError, Problem
from ..pantograph.build_cost import check_bodies
from ..machine import available_memory_MiB
from .cost import check_cost
from .result import RunResult
from .scaffold import RunScaffold


class Solver(Protocol):
    """What :func:`simulate` calls (a solver module, or any object with this method)."""

    def run(self, cfg: SimulationConfig, scaffold: RunScaffold, static: StaticSolution | None) -> RunResult:
        """Step ``cfg`` from its static state (``static``: a form-found catenary of the same model
        to start from, or None), reporting through ``scaffold`` and returning ``scaffold.result(...)``."""


# implementations registered as objects, by (solver name, dimensions)
_REGISTERED: dict[tuple[str, int], Solver] = {}


def register_solver(spec: SolverSpec, planar: Solver | None = None, spatial: Solver | None = None) -> None:
    """Add a solver: ``spec`` joins :data:`~pantocat.config.solvers.SOLVERS` (the YAML reader, the
    CLI's choices and the configuration checks read it there); ``planar`` / ``spatial`` run it for
    ``dimensions: 2`` / ``3`` (None: the modules ``spec`` names, imported when a run needs them)."""
    SOLVERS[spec.name] = spec
    for dimensions, solver in ((2, planar), (3, spatial)):
        if solver is not None:
            _REGISTERED[(spec.name, dimensions)] = solver


def spec_of(cfg: SimulationConfig) -> SolverSpec:
    return SOLVERS[cfg.solver.mode]


def _has_model(spec: SolverSpec, dimensions: int) -> bool:
    return (spec.name, dimensions) in _REGISTERED or bool(spec.implementation(dimensions))


def solver_of(cfg: SimulationConfig) -> Solver:
    """The implementation that runs ``cfg`` (its module imported on first use)."""
    spec = spec_of(cfg)
    registered = _REGISTERED.get((spec.name, cfg.dimensions))
    return registered if registered is not None else importlib.import_module(spec.implementation(cfg.dimensions))


def check(cfg: SimulationConfig) -> None:
    """Refuse, before anything is built or written, a configuration its solver cannot run (one
    changed in Python after loading: the reader already reports these for files)."""
    spec = spec_of(cfg)
    problems = spec.problems(cfg.pantographs, cfg.contact, cfg.solver.wire_model)
    if not _has_model(spec, cfg.dimensions):
        problems.append(("mode", spec.dimension_problem(cfg.dimensions) or f"mode '{spec.name}' has no "
                                 f"{cfg.dimensions}D model"))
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
    scaffold = RunScaffold(cfg, progress, solution_file if spec.solution_file else None)
    return solver_of(cfg).run(cfg, scaffold, static)
