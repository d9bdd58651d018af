"""From a :class:`RunResult` to the numbers and files a person reads."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ..solver.result import RunResult
from .lateral import lateral_block, lateral_columns
from .output import write_csv, write_json
from .statistics import ForceStatistics, force_statistics, lowpass, max_uplift_at_supports
from .warnings import run_warnings
from ..pantograph import mean_contact_force

QUANTITIES = ("mean_N", "std_N", "stat_max_N", "stat_min_N", "max_N", "min_N", "contact_loss_pct", "uplift_max_mm")


def pantograph_statistics(result: RunResult, name: str) -> ForceStatistics:
    """EN 50317 statistics of a pantograph's force (the sum of its strips, at the pantograph's
    position) over the analysis section."""
    cfg = result.config
    return force_statistics(result.time, result.total_force(name), result.positions[name], cfg.section(),
                            cfg.analysis.filter_hz)


def summarize(result: RunResult) -> dict:
    cfg = result.config
    section = cfg.section()
    panto = []
    for p in cfg.pantographs:
        strips = result.strips_of(p.name)
        # the pantograph's force is the sum of its strips, taken at the pantograph position
        total = pantograph_statistics(result, p.name)
        entry = {"name": p.name, "model": p.model.name, "start_m": p.start,
                 "expected_mean_N": mean_contact_force(p.model, cfg.speed), "stats": total.as_dict()}
        if len(strips) > 1:
            entry["strips"] = [{"name": s.strip, "stats": force_statistics(
                result.time, s.force, result.positions[p.name] + s.x_offset, section,
                cfg.analysis.filter_hz).as_dict()} for s in strips]
        if cfg.dimensions == 3:
            entry["lateral"] = lateral_block(result, p.name)
        if p.name in result.info.get("mean_force_hold", {}):
            entry["mean_force_hold"] = result.info["mean_force_hold"][p.name]
        sig = result.signals.get(p.name, {})
        if sig:  # extremes of the recorded signals (head strokes, pressures): what study constraints check
            entry["signal_ranges"] = {k: [float(np.min(v)), float(np.max(v))] for k, v in sig.items() if len(v)}
        panto.append(entry)
    uplift = max_uplift_at_supports(result.support_x, result.support_uplift, section)
    simulated = float(result.time[-1] - result.time[0])
    wall = float(sum(result.wall_time.values()))
    return {
        **({"dimensions": 3} if cfg.dimensions == 3 else {}),
        "name": cfg.name,
        "file": cfg.file,
        "catenary": cfg.catenary.name,
        "speed_kmh": cfg.speed * 3.6,
        "wave_speed_kmh": cfg.catenary.contact_wire.wave_speed * 3.6,
        "simulated_time_s": simulated,
        "wall_time_s": wall,
        "wall_time_breakdown_s": result.wall_time,
        "real_time_factor": wall / simulated if simulated > 0 else None,
        "steps": result.steps,
        "newton_iterations_per_step": result.newton_iterations / max(result.steps, 1),
        "time_step_s": cfg.solver.time_step,
        "solver": cfg.solver.mode,
        "analysis_section_m": list(section),
        "filter_hz": cfg.analysis.filter_hz,
        "uplift_max_mm": uplift * 1e3 if np.isfinite(uplift) else None,  # None: no support in the section
        "pantographs": panto,
        "warnings": run_warnings(result),  # doubts about the results: [{code, message, where}]
    }


def timeseries_columns(result: RunResult) -> dict[str, np.ndarray]:
    cfg = result.config
    lead = max(cfg.pantographs, key=lambda p: p.start)
    dt = float(np.median(np.diff(result.time)))
    cols = {"time_s": result.time, "position_m": result.positions[lead.name]}
    for p in cfg.pantographs:
        cols[f"{p.name}_position_m"] = result.positions[p.name]
        total = result.total_force(p.name)
        cols[f"{p.name}_force_N"] = total
        cols[f"{p.name}_force_filtered_N"] = lowpass(total, dt, cfg.analysis.filter_hz)
        for s in result.strips_of(p.name):
            prefix = f"{p.name}_{s.strip}" if len(result.strips_of(p.name)) > 1 else p.name
            if prefix != p.name:
                cols[f"{prefix}_force_N"] = s.force
                cols[f"{prefix}_force_filtered_N"] = lowpass(s.force, dt, cfg.analysis.filter_hz)
            cols[f"{prefix}_strip_height_m"] = s.height
        cols.update(lateral_columns(result, p.name))
    for k, v in result.signals.items():
        for name, values in v.items():
            cols[f"{k}_{name}"] = values
    return cols


def write_run_outputs(result: RunResult, out: Path, summary: dict, pending=None) -> list[Path]:
    """timeseries.csv, plots, report.html and summary.json (written last: its presence means
    complete). ``pending``: the PNGs of :func:`figure_names` handed to a
    :class:`~pantocat.post.figure_process.FigureProcess` (None: drawn here)."""
    from .figure_process import draw_figures, figure_names
    from .report import write_run_report

    out = Path(out)
    names = figure_names(result)
    files = [write_csv(out / "timeseries.csv", timeseries_columns(result))]
    files += pending.wait() if pending is not None else draw_figures(names, result, summary, out)
    files.append(write_run_report(out, summary))
    files.append(write_json(out / "summary.json", summary))
    return files
