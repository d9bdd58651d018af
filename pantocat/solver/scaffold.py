"""What every solver's run shares: progress reports, the per-pantograph signal recording, the
solution file written under a temporary name, the divergence report and the :class:`RunResult`.

A solver keeps only its own stepping; everything a user sees of a run is made here the same way
for all of them.
"""
from __future__ import annotations

from contextlib import contextmanager
from pathlib import Path
from typing import Callable, Iterator

import exudyn as exu
import numpy as np

from ..config.simulation import PantographPlacement, SimulationConfig
from ..errors import SolverError
from ..pantograph.base import PantographHandles
from . import solution_file
from .result import RunResult, StripSeries

PROGRESS_PERIOD = 0.02  # s of simulated time between progress reports


def lead_pantograph(cfg: SimulationConfig) -> PantographPlacement:
    """The pantograph furthest along the line: progress and divergence reports follow it."""
    return max(cfg.pantographs, key=lambda p: p.start)


def divergence_error(cfg: SimulationConfig, t_fail: float, why: str) -> SolverError:
    """A divergence reported the same way by every solver: when, where, what to try."""
    lead = lead_pantograph(cfg)
    h = cfg.solver.time_step
    x = lead.start + cfg.speed * t_fail
    span = 1 + int(np.searchsorted(cfg.catenary.support_x, x, side="right")) - 1
    hint = ""
    if cfg.solver.mode == "cosim":
        hint = (f" In co-simulation also try a smaller solver.mb_tolerance (now {cfg.solver.mb_tolerance:g}) "
                "or solver.mb_max_step.")
    return SolverError(
        f"the dynamic solver diverged at t = {t_fail:.4f} s, pantograph '{lead.name}' at x = {x:.1f} m "
        f"(span {span}) [{why}]. Try a smaller solver.time_step (now {h * 1e3:g} ms), more numerical "
        f"damping (solver.spectral_radius lower than {cfg.solver.spectral_radius:g}), or a softer "
        "contact stiffness." + hint)


class SignalRecorder:
    """The scalar signals each pantograph offers (pressure, piston stroke, ...), one value per record."""

    def __init__(self, pantographs: list[PantographHandles]):
        self._fns = [(ph.name, k, fn) for ph in pantographs for k, fn in ph.signals.items()]
        self._values = {ph.name: {k: [] for k in ph.signals} for ph in pantographs}

    def record(self, mbs: exu.MainSystem) -> None:
        for name, k, fn in self._fns:
            self._values[name][k].append(fn(mbs))

    def arrays(self) -> dict[str, dict[str, np.ndarray]]:
        return {k: {n: np.array(v) for n, v in d.items()} for k, d in self._values.items() if d}


class RunScaffold:
    """One run's shared machinery, made by :func:`pantocat.solver.registry.simulate`."""

    def __init__(self, cfg: SimulationConfig, progress: Callable[[float, float], None] | None = None,
                 solution_file: str | Path | None = None):
        self.cfg = cfg
        self.lead = lead_pantograph(cfg)
        self.every = max(1, int(PROGRESS_PERIOD / cfg.solver.time_step))
        self._progress = progress
        self.solution_file = Path(solution_file) if solution_file is not None else None
        self._tmp: Path | None = None
        self.disk_full: list[dict] = []  # files that did not fit: {file, needed_bytes}

    def report(self, step: int, t: float) -> None:
        """Progress after step number ``step`` (time t): every :data:`PROGRESS_PERIOD` of simulated time."""
        if self._progress is not None and step % self.every == 0:
            self._progress(t, self.lead.start + self.cfg.speed * t)

    # -- the viewer's solution file ------------------------------------------------------------
    def write_solution(self, ss: exu.SimulationSettings) -> None:
        """Let Exudyn write the solution file to ``<file>.part`` (binary, every output write period);
        :meth:`keep_solution` renames it once the run has finished, :meth:`drop_solution` removes it."""
        if self.solution_file is None:
            return
        self._tmp = Path(str(self.solution_file) + ".part")
        ss.solution.file.write = True
        ss.solution.file.binary = True
        ss.solution.file.name = str(self._tmp)
        ss.solution.file.writePeriod = self.cfg.output.write_period
        ss.solution.file.writeInitialValues = True

    def keep_solution(self) -> None:
        """Rename the finished solution file, if Exudyn wrote it to the end; else (a full disk:
        Exudyn does not say) remove it and note it in ``disk_full``: the run's other results are
        still written, and the run ends with the message (exit code 3)."""
        if self._tmp is None:
            return
        state = solution_file.inspect(self._tmp)
        cfg = self.cfg
        if state.whole:  # its end mark written: Exudyn wrote it to the end
            self._tmp.replace(self.solution_file)
            return
        self._tmp.unlink(missing_ok=True)
        self._tmp = None
        self.disk_full.append({"file": str(self.solution_file),
                               "needed_bytes": state.bytes_for(cfg.duration, cfg.output.write_period)})

    def drop_solution(self) -> None:
        if self._tmp is not None:
            self._tmp.unlink(missing_ok=True)

    # -- solving -------------------------------------------------------------------------------
    @contextmanager
    def solving(self, outcome: dict) -> Iterator[None]:
        """Run an Exudyn solve inside: ``outcome["ok"]`` / ``outcome["why"]`` say whether it finished.
        Exudyn reports a diverging model as a RuntimeError; an error in pantocat's own user
        functions (Exudyn names them) is a bug and is raised as it is."""
        try:
            yield
        except Exception as exc:
            if "USER FUNCTION" in str(exc):
                raise
            outcome["ok"], outcome["why"] = False, " ".join(str(exc).split()) or type(exc).__name__

    def diverged(self, t_fail: float, why: str) -> SolverError:
        self.drop_solution()
        return divergence_error(self.cfg, t_fail, why)

    # -- the result ----------------------------------------------------------------------------
    def result(self, time: np.ndarray, strips: list[StripSeries], support_uplift: np.ndarray,
               wall_time: dict[str, float], steps: int, newton_iterations: int,
               signals: dict | None = None, info: dict | None = None, drawing: dict | None = None) -> RunResult:
        cfg = self.cfg
        positions = {p.name: p.start + cfg.speed * time for p in cfg.pantographs}
        solution = str(self.solution_file) if self._tmp is not None else None
        if self.disk_full:
            info = {**(info or {}), "disk_full": list(self.disk_full)}
        return RunResult(config=cfg, time=time, positions=positions, strips=strips,
                         support_x=np.array(cfg.catenary.support_x), support_uplift=support_uplift,
                         wall_time=wall_time, steps=steps, newton_iterations=newton_iterations,
                         signals=signals or {}, solution_file=solution, info=info or {}, drawing=drawing)
