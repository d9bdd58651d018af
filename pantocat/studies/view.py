"""Play a run's solution file in Exudyn's viewer: the system is rebuilt from its simulation file."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from exudyn.utilities import LoadSolutionFile

from ..config.simulation import SimulationConfig
from ..errors import PantocatError
from ..solver.monolithic import build_monolithic


def load_for_viewer(cfg: SimulationConfig, solution_file: str | Path):
    """(SystemContainer, MainSystem, solution) ready for ``exudyn.interactive.SolutionViewer``."""
    path = Path(solution_file)
    if not path.is_file():
        raise PantocatError(f"{path}: solution file not found (Exudyn runs write DIR/solution.sol; the fast solver, "
                            "mode: fast, writes none)")
    # the tensioned-beam wires have nothing to draw; the ANCF model has the same nodes and coordinates
    # (in 3D: the wires, droppers and arms; strips and horns on the head)
    m = build_monolithic(cfg.with_changes(solver=replace(cfg.solver, wire_model="ancf")))
    m.mbs.Assemble()
    solution = LoadSolutionFile(str(path), verbose=False)
    n_model, n_file = m.mbs.systemData.ODE2Size(), int(solution["columnsExported"][0])
    if n_model != n_file:
        raise PantocatError(f"{path}: {n_file} coordinates per frame, but '{cfg.file}' builds a system with "
                            f"{n_model}: give the simulation file this solution was made with")
    return m.SC, m.mbs, solution


def view(cfg: SimulationConfig, solution_file: str | Path) -> None:
    from exudyn.interactive import SolutionViewer

    SC, mbs, solution = load_for_viewer(cfg, solution_file)
    SC.visualizationSettings.nodes.show = False
    SolutionViewer(mbs, solution)
