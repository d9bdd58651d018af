"""Parametric sweeps: one simulation file run at several values of one setting (train speed), each
case in its own result folder, so an interrupted sweep resumes without repeating finished cases.

    name: ...
    simulation: en50318-300kmh-fast.yaml
    sweep:
      speed: [200 km/h, 250 km/h, 300 km/h]
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from ..config.fields import Reader, load_yaml_file
from ..config.registry import resolve
from ..config.simulation import SimulationConfig, load_simulation
from ..errors import ConfigError, Problem

PARAMETERS = {"speed": "m/s"}  # what a sweep can vary, with its SI unit


@dataclass(frozen=True)
class Sweep:
    name: str
    file: str
    parameter: str
    values: tuple[float, ...]          # SI
    cases: tuple[SimulationConfig, ...]


def load_sweep(path: str | Path) -> Sweep:
    r = Reader(str(path), load_yaml_file(path))
    name = r.string("name", default=Path(path).stem)
    sim_name = r.string("simulation")
    s = r.section("sweep")
    parameter, values = "", []
    if s is not None:
        keys = [k for k in s.data if k in PARAMETERS]
        if len(keys) != 1:
            r.error("sweep", f"give exactly one parameter to vary; allowed: {', '.join(PARAMETERS)}")
        else:
            parameter = keys[0]
            values = s.quantity_list(parameter, PARAMETERS[parameter], positive=True)
            if not values:
                s.error(parameter, "expected at least one value")
        s.finish()
    r.finish()
    r.raise_if_problems()
    base = load_simulation(resolve(sim_name, "study", path, str(path), "simulation"))
    c_wave = base.catenary.contact_wire.wave_speed
    too_fast = [v for v in values if v >= c_wave]
    if too_fast:
        raise ConfigError([Problem(str(path), f"sweep.{parameter}",
                                   f"{', '.join(f'{v * 3.6:.0f} km/h' for v in too_fast)} at or above the contact wire's "
                                   f"wave speed {c_wave * 3.6:.0f} km/h: no steady contact is possible")])
    cases = tuple(base.with_changes(speed=v) for v in values)
    return Sweep(name, str(path), parameter, tuple(values), cases)


def case_folder(out: str | Path, sweep: Sweep, i: int) -> Path:
    return Path(out) / f"{i:02d}-{sweep.parameter}-{sweep.values[i] * 3.6:.0f}kmh"


def _case(cfg: SimulationConfig, folder: Path) -> tuple[dict, bool]:
    """One case in a worker process (imports, compiled kernels and the static state stay warm
    there from one case to the next)."""
    from .run import run_or_resume

    return run_or_resume(cfg, folder)


def _summaries(sweep: Sweep, out: str | Path, progress, workers: int) -> list[tuple[dict, bool]]:
    """(summary, resumed) of every case: in this process, or on ``workers`` warm worker processes."""
    from .run import run_or_resume

    if workers <= 1:
        return [run_or_resume(cfg, case_folder(out, sweep, i),
                              (lambda i: (lambda t, x: progress(i, t, x)))(i) if progress else None)
                for i, cfg in enumerate(sweep.cases)]
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor, as_completed

    done: dict[int, tuple[dict, bool]] = {}
    with ProcessPoolExecutor(max_workers=workers, mp_context=mp.get_context("spawn")) as pool:
        futures = {pool.submit(_case, cfg, case_folder(out, sweep, i)): i for i, cfg in enumerate(sweep.cases)}
        for fut in as_completed(futures):
            i = futures[fut]
            done[i] = fut.result()
            if progress:
                cfg = sweep.cases[i]
                progress(i, cfg.duration, max(p.start for p in cfg.pantographs) + cfg.travel())
    return [done[i] for i in range(len(sweep.cases))]


def run_sweep(sweep: Sweep, out: str | Path, progress: Callable[[int, float, float], None] | None = None,
              workers: int = 1) -> dict:
    """Run every case into ``out/NN-...``; a case whose folder holds a complete result of the same
    configuration is read back, not run again. ``workers`` > 1: cases go to that many worker
    processes, each kept warm from case to case. Returns the per-case statistics."""
    from ..post.output import write_json

    rows = []
    for i, (summary, resumed) in enumerate(_summaries(sweep, out, progress, workers)):
        folder = case_folder(out, sweep, i)
        rows.append({"speed_kmh": summary["speed_kmh"], "folder": folder.name, "resumed": resumed,
                     "uplift_max_mm": summary["uplift_max_mm"], "wall_time_s": summary["wall_time_s"],
                     "pantographs": [{"name": p["name"], **p["stats"]} for p in summary["pantographs"]]})
    result = {"sweep": sweep.name, "parameter": sweep.parameter, "simulation": sweep.cases[0].file, "cases": rows}
    write_json(Path(out) / "sweep.json", result)
    return result


def sweep_figure(result: dict):
    """Mean, mean +- 3 sigma, actual max and min of each pantograph's force, and uplift, against speed."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    v = np.array([c["speed_kmh"] for c in result["cases"]])
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True, gridspec_kw={"height_ratios": [3, 1.4]})
    for k, name in enumerate(p["name"] for p in result["cases"][0]["pantographs"]):
        st = {q: np.array([c["pantographs"][k][q] for c in result["cases"]]) for q in ("mean_N", "std_N", "max_N", "min_N")}
        color = f"C{k}"
        ax.plot(v, st["mean_N"], "o-", color=color, label=f"{name}: mean")
        ax.fill_between(v, st["mean_N"] - 3 * st["std_N"], st["mean_N"] + 3 * st["std_N"], color=color, alpha=0.15,
                        label=f"{name}: mean +- 3 sigma")
        ax.plot(v, st["max_N"], "^--", color=color, lw=0.8, label=f"{name}: actual max / min")
        ax.plot(v, st["min_N"], "v--", color=color, lw=0.8)
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_ylabel("contact force, 20 Hz [N]")
    ax.set_title(result["sweep"])
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    ax2.plot(v, [c["uplift_max_mm"] for c in result["cases"]], "s-", color="tab:green")
    ax2.set_ylabel("max uplift at supports [mm]")
    ax2.set_xlabel("train speed [km/h]")
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def sweep_table(result: dict) -> str:
    lines = [f"{result['sweep']}", f"  {'speed':>9} {'pantograph':<12} {'mean':>7} {'sigma':>7} {'max':>7} {'min':>7} "
             f"{'loss %':>7} {'uplift':>7}  run"]
    for c in result["cases"]:
        run = "resumed" if c["resumed"] else "%.1f s" % c["wall_time_s"]
        for p in c["pantographs"]:
            lines.append(f"  {c['speed_kmh']:5.0f} km/h {p['name']:<12} {p['mean_N']:7.1f} {p['std_N']:7.1f} "
                         f"{p['max_N']:7.1f} {p['min_N']:7.1f} {p['contact_loss_pct']:7.2f} {c['uplift_max_mm']:5.1f} mm"
                         f"  {run}")
    return "\n".join(lines)
