"""What a dynamic run produces, solver-independent: post-processing reads only this."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..config.simulation import SimulationConfig


@dataclass
class StripSeries:
    pantograph: str
    strip: str
    x_offset: float
    force: np.ndarray    # N, contact force per recorded step
    height: np.ndarray   # m, strip height per recorded step


@dataclass(kw_only=True)
class RunResult:
    config: SimulationConfig
    time: np.ndarray                       # s
    positions: dict[str, np.ndarray]       # pantograph name -> position along the line (m)
    strips: list[StripSeries]
    support_x: np.ndarray                  # m, supports whose uplift was recorded
    support_uplift: np.ndarray             # m, (time, support): CW rise above its static height
    wall_time: dict[str, float]            # s per phase: static, build, dynamics
    steps: int
    newton_iterations: int
    signals: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)
    solution_file: str | None = None
    # solver-specific facts (co-simulation: MB steps, FE/MB wall-time split); not post-processed
    info: dict = field(default_factory=dict)
    # what pictures need (solver/drawing.py): node columns, references, static heights; the fast
    # solver adds its recorded frames ("frames": {"time", "coordinates"}); None: nothing to draw
    drawing: dict | None = None

    def strips_of(self, pantograph: str) -> list[StripSeries]:
        return [s for s in self.strips if s.pantograph == pantograph]

    def total_force(self, pantograph: str) -> np.ndarray:
        return np.sum([s.force for s in self.strips_of(pantograph)], axis=0)
