"""One simulation from a simulation file to its result folder."""
from __future__ import annotations

import dataclasses
import json
from pathlib import Path
from typing import Callable

from ..config.simulation import SimulationConfig
from ..post.geometry import FRAMES, GEOMETRY, write_drawing
from ..post.output import plain, write_json
from ..post.figure_process import FigureProcess, figure_names
from ..post.summary import summarize, write_run_outputs
from ..solver import registry
from ..solver.cost import check_cost
from ..solver.result import RunResult
from .trim import hold_mean_force


def resolved_configuration(cfg: SimulationConfig) -> dict:
    """The configuration as the solver saw it: SI values, resolved files, defaults filled in."""
    def plain(obj):
        if dataclasses.is_dataclass(obj):
            return {f.name: plain(getattr(obj, f.name)) for f in dataclasses.fields(obj) if f.name != "provenance"}
        if isinstance(obj, (list, tuple)):
            return [plain(v) for v in obj]
        return obj

    out = plain(cfg)
    out["analysis"]["section"] = list(cfg.section())
    out["distance"] = cfg.travel()
    out["units"] = "SI (m, s, kg, N)"
    out["provenance"] = {k: {"label": v.label, "source": v.source}
                         for part in (cfg, cfg.catenary, *[p.model for p in cfg.pantographs])
                         for k, v in getattr(part, "provenance", {}).items()}
    return out


def simulate(cfg: SimulationConfig, progress: Callable[[float, float], None] | None = None,
             solution_file: str | Path | None = None, force: bool = False) -> RunResult:
    """Run a simulation with the solver its configuration names (:mod:`pantocat.solver.registry`);
    a pantograph with a ``mean_force`` is held there (:mod:`pantocat.studies.trim`, a few runs)."""
    return hold_mean_force(cfg, lambda c: registry.simulate(c, progress, solution_file, force=force))


def cached_summary(cfg: SimulationConfig, out: str | Path) -> dict | None:
    """The summary of a finished run of exactly this configuration in ``out``, else None."""
    out = Path(out)
    try:
        summary = json.loads((out / "summary.json").read_text())
        resolved = json.loads((out / "resolved_config.json").read_text())
    except (OSError, ValueError):
        return None
    same = json.loads(json.dumps(plain(resolved_configuration(cfg)))) == resolved
    return summary if same else None


def run_to_folder(cfg: SimulationConfig, out: str | Path,
                  progress: Callable[[float, float], None] | None = None, force: bool = False,
                  figures: FigureProcess | None = None) -> dict:
    """Simulate and write the result files into ``out`` (``outputs: files: statistics``: the
    summary and the resolved configuration only, no time series, plots or solution file);
    returns the summary. ``figures``: a process that draws the PNGs (started before the run)."""
    out = Path(out)
    statistics_only = cfg.output.files == "statistics"
    solution = out / "solution.sol" if cfg.output.solution_file and not statistics_only else None
    if not force:
        check_cost(cfg)  # refused before anything is written
    if solution is not None:
        out.mkdir(parents=True, exist_ok=True)
    result = simulate(cfg, progress, solution, force=force)
    if solution is not None and result.solution_file is None:
        solution.unlink(missing_ok=True)  # the fast solver writes none: no stale file from an older run
    return write_result_folder(result, out, cfg, figures)


def write_result_folder(result: RunResult, out: str | Path, cfg: SimulationConfig | None = None,
                        figures: FigureProcess | None = None) -> dict:
    """Every result file of a finished simulation into ``out`` (summary.json last); returns the summary.
    ``cfg``: the configuration as asked (a held mean force's run has another static uplift), which a
    resumed study compares. ``figures``: a process that draws the PNGs while this one writes the rest."""
    out = Path(out)
    summary = summarize(result)
    write_json(out / "resolved_config.json", resolved_configuration(cfg or result.config))
    if result.config.output.files == "statistics":
        write_json(out / "summary.json", summary)  # written last: its presence means complete
        return summary
    pending = figures.submit(figure_names(result), result, summary, out) if figures is not None else None
    if result.drawing is not None:
        write_drawing(result.drawing, out)  # what `pantocat render` and `export` read
    else:
        for stale in (GEOMETRY, FRAMES):
            (out / stale).unlink(missing_ok=True)
    write_run_outputs(result, out, summary, pending)
    return summary


def run_or_resume(cfg: SimulationConfig, out: str | Path,
                  progress: Callable[[float, float], None] | None = None) -> tuple[dict, bool]:
    """(summary, resumed): the finished result of this configuration in ``out`` if there is one,
    else a fresh run into ``out``. What makes an interrupted study resume case by case."""
    summary = cached_summary(cfg, out)
    if summary is not None:
        return summary, True
    return run_to_folder(cfg, out, progress), False
