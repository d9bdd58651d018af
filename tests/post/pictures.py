"""Short runs with everything pictures need (the solution file on), shared by the picture tests."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from pantocat.config.simulation import load_simulation
from pantocat.solver.result import RunResult
from pantocat.studies.run import simulate, write_result_folder

from ..conftest import STUDIES


def short_run(study: str, out: Path, distance: float = 30.0) -> RunResult:
    """``studies/<study>.yaml`` over ``distance`` m (the section: every pantograph's stretch), its
    result folder written to ``out``; returns the RunResult."""
    cfg = load_simulation(STUDIES / f"{study}.yaml")
    starts = [p.start for p in cfg.pantographs]
    cfg = replace(cfg, distance=distance, output=replace(cfg.output, solution_file=True),
                  analysis=replace(cfg.analysis, section=(min(starts), max(starts) + distance)))
    out.mkdir(parents=True, exist_ok=True)
    result = simulate(cfg, solution_file=out / "solution.sol")
    write_result_folder(result, out)
    return result
