"""Exudyn simulation settings every solve in pantocat starts from: no solution file, no banner,
no statistics printed (a study runs thousands of solves; the output is ours to write)."""
from __future__ import annotations

import exudyn as exu


def quiet_settings() -> exu.SimulationSettings:
    ss = exu.SimulationSettings()
    ss.solution.file.write = False
    ss.timeIntegration.verboseMode = 0
    ss.staticSolver.verboseMode = 0
    ss.show.computationTime = False
    ss.show.statistics = False
    return ss
