"""One simulation from a simulation file to its result folder."""
from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Callable

from ..config.simulation import SimulationConfig
from ..post.output import write_json
from ..post.summary import summarize, write_run_outputs
from ..solver.result import RunResult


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
             solution_file: str | Path | None = None) -> RunResult:
    """Run a simulation with the solver its configuration names (and in the dimensions it names)."""
    if cfg.dimensions == 3:  # config/three_d.py lets only the monolithic solver through
        from ..solver.monolithic3d import run_monolithic_3d

        return run_monolithic_3d(cfg, progress=progress, solution_file=solution_file)
    if cfg.solver.mode == "cosim":
        from ..solver.cosim import run_cosim

        return run_cosim(cfg, progress=progress, solution_file=solution_file)
    if cfg.solver.mode == "linear":
        from ..solver.linear import run_linear

        return run_linear(cfg, progress=progress)
    from ..solver.monolithic import run_monolithic

    return run_monolithic(cfg, progress=progress, solution_file=solution_file)


def cached_summary(cfg: SimulationConfig, out: str | Path) -> dict | None:
    """The summary of a finished run of exactly this configuration in ``out``, else None."""
    import json

    out = Path(out)
    try:
        summary = json.loads((out / "summary.json").read_text())
        resolved = json.loads((out / "resolved_config.json").read_text())
    except (OSError, ValueError):
        return None
    same = json.loads(json.dumps(_plain_json(resolved_configuration(cfg)))) == resolved
    return summary if same else None


def _plain_json(data):
    from ..post.output import _plain

    return _plain(data)


def run_to_folder(cfg: SimulationConfig, out: str | Path,
                  progress: Callable[[float, float], None] | None = None) -> dict:
    """Simulate and write every result file into ``out``; returns the summary."""
    out = Path(out)
    solution = out / "solution.sol" if cfg.output.solution_file else None
    if solution is not None:
        out.mkdir(parents=True, exist_ok=True)
    result = simulate(cfg, progress, solution)
    if solution is not None and result.solution_file is None:
        solution.unlink(missing_ok=True)  # the fast solver writes none: no stale file from an older run
    summary = summarize(result)
    write_json(out / "resolved_config.json", resolved_configuration(cfg))
    write_run_outputs(result, out, summary)
    return summary


def run_or_resume(cfg: SimulationConfig, out: str | Path,
                  progress: Callable[[float, float], None] | None = None) -> tuple[dict, bool]:
    """(summary, resumed): the finished result of this configuration in ``out`` if there is one,
    else a fresh run into ``out``. What makes an interrupted study resume case by case."""
    summary = cached_summary(cfg, out)
    if summary is not None:
        return summary, True
    return run_to_folder(cfg, out, progress), False
