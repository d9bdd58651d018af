"""Parametric studies: one simulation file run with any of its values changed by parameter path
(:mod:`pantocat.studies.parameters`), as a grid (every combination) or as named cases, each case
in its own result folder so an interrupted study resumes without repeating finished cases; the
cases run in this process or on a Dask cluster (:mod:`pantocat.studies.engine`).

    name: ...
    simulation: benchmark55-300kmh.yaml
    grid:                          # every combination of the listed values
      - {path: pantograph.masses.head.mass, values: ['6 kg', '7.5 kg']}
      - {path: speed, values: ['250 km/h', '300 km/h']}
    # or
    cases:
      - name: mechanical
        parameters: {pantograph: ../models/pantographs/x-mechanical.yaml}
      - name: pneumatic-soft
        parameters: {pantograph: ../models/pantographs/x-pneumatic.yaml,
                     pantograph.head_suspension.stiffness: '350 N/m'}
    # or, the first form (speed only):
    sweep:
      speed: [200 km/h, 250 km/h, 300 km/h]
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from ..config.fields import Reader, load_yaml_file
from ..config.registry import resolve
from ..config.simulation import SimulationConfig, load_simulation
from ..errors import ConfigError, Problem
from .parameters import apply_all, case_name, check_speeds

PARAMETERS = {"speed": "m/s"}  # what the first (``sweep:``) form can vary, with its SI unit


@dataclass(frozen=True)
class Case:
    name: str
    parameters: dict[str, Any]      # path -> value as written (with its unit)
    config: SimulationConfig


@dataclass(frozen=True)
class Sweep:
    name: str
    file: str
    cases_: tuple[Case, ...]
    parameter: str = ""             # the first form: the one parameter varied
    values: tuple[float, ...] = field(default=())
    form: str = "cases"             # the study file's key that lists the cases: sweep, grid or cases

    @property
    def cases(self) -> tuple[SimulationConfig, ...]:
        return tuple(c.config for c in self.cases_)


def _read_grid(r: Reader) -> list[tuple[str, dict]]:
    axes = []
    for g in r.sections("grid"):
        path = g.string("path")
        raw = g.data.get("values") if g.has("values") else None
        if not isinstance(raw, list) or not raw:
            g.error("values", "expected a non-empty list of values with their units")
            raw = []
        g.finish()
        axes.append((path, g.key_path("values"), raw))
    out = []
    for combo in itertools.product(*[[(p, v) for v in vals] for p, _, vals in axes]):
        params = dict(combo)
        out.append((case_name(params), params))
    return out


def _read_cases(r: Reader) -> list[tuple[str, dict, str]]:
    out = []
    for c in r.sections("cases"):
        name = c.string("name")
        params = c.data.get("parameters") if c.has("parameters") else None
        if not isinstance(params, dict) or not params:
            c.error("parameters", "expected a mapping of parameter paths to values")
            params = {}
        c.finish()
        out.append((name, dict(params), c.key_path("parameters")))
    names = [n for n, _, _ in out]
    if len(set(names)) != len(names):
        r.error("cases", f"case names must be unique, got {names}")
    return out


def load_sweep(path: str | Path) -> Sweep:
    r = Reader(str(path), load_yaml_file(path))
    name = r.string("name", default=Path(path).stem)
    r.string("description", default="")
    sim_name = r.string("simulation")
    forms = [k for k in ("sweep", "grid", "cases") if k in r.data]
    if len(forms) != 1:
        r.error(None, f"give exactly one of 'sweep', 'grid' or 'cases', got {', '.join(forms) or 'none'}")
    parameter, values, raw_cases = "", [], []
    if "sweep" in forms:
        s = r.section("sweep")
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
    elif "grid" in forms:
        raw_cases = [(n, p, "grid") for n, p in _read_grid(r)]
    elif "cases" in forms:
        raw_cases = _read_cases(r)
    for k in ("sweep", "grid", "cases"):
        r.has(k)  # known keys: only one of them may be given (checked above)
    r.finish()
    r.raise_if_problems()
    base = load_simulation(resolve(sim_name, "study", path, str(path), "simulation"))
    if parameter:
        c_wave = base.catenary.contact_wire.wave_speed
        too_fast = [v for v in values if v >= c_wave]
        if too_fast:
            raise ConfigError([Problem(str(path), f"sweep.{parameter}",
                                       f"{', '.join(f'{v * 3.6:.0f} km/h' for v in too_fast)} at or above the contact "
                                       f"wire's wave speed {c_wave * 3.6:.0f} km/h: no steady contact is possible")])
        cases = tuple(Case(f"{parameter}-{v * 3.6:.0f}kmh", {parameter: f"{v * 3.6:g} km/h"}, base.with_changes(speed=v))
                      for v in values)
        return Sweep(name, str(path), cases, parameter, tuple(values), form="sweep")
    cases, problems = [], []
    for cname, params, key in raw_cases:
        try:
            cfg = apply_all(base, params, str(path), key)
            check_speeds(cfg, str(path), key)
            cases.append(Case(cname, params, cfg.with_changes(name=f"{base.name}: {cname}")))
        except ConfigError as exc:
            problems.extend(exc.problems)
    if problems:
        raise ConfigError(problems)
    return Sweep(name, str(path), tuple(cases), form=forms[0])


def case_folder(out: str | Path, sweep: Sweep, i: int) -> Path:
    return Path(out) / f"{i:02d}-{sweep.cases_[i].name}"


def run_sweep(sweep: Sweep, out: str | Path, progress: Callable[[int, float, float], None] | None = None,
              engine=None) -> dict:
    """Run every case into ``out/NN-name`` (on ``engine``'s Dask cluster if given); a case whose
    folder holds a complete result of the same configuration is read back, not run again.
    Writes and returns ``sweep.json``: ``cases: [{name, parameters, pantographs: [{name, stats}]}]``."""
    from ..post.output import write_json
    from .engine import map_cases
    from .run import cached_summary
    from .study_cost import check_study

    todo = [c.config for i, c in enumerate(sweep.cases_) if cached_summary(c.config, case_folder(out, sweep, i)) is None]
    check_study(todo, len(todo), engine.workers if engine is not None else 1, out, sweep.file, sweep.form, disk=False)
    results = map_cases([(c.config, case_folder(out, sweep, i)) for i, c in enumerate(sweep.cases_)], engine, progress)
    rows = []
    for i, (case, (summary, resumed)) in enumerate(zip(sweep.cases_, results)):
        rows.append({"name": case.name, "parameters": case.parameters, "folder": case_folder(out, sweep, i).name,
                     "resumed": resumed, "speed_kmh": summary["speed_kmh"], "uplift_max_mm": summary["uplift_max_mm"],
                     "wall_time_s": summary["wall_time_s"],
                     # stats also flat beside 'stats', as the first sweep.json had them
                     "pantographs": [{"name": p["name"], "stats": p["stats"], **p["stats"],
                                      **{k: p[k] for k in ("signal_ranges", "mean_force_hold") if k in p}}
                                     for p in summary["pantographs"]]})
    result = {"sweep": sweep.name, "parameter": sweep.parameter, "simulation": sweep.cases[0].file, "cases": rows}
    write_json(Path(out) / "sweep.json", result)
    return result


def sweep_figure(result: dict):
    """The sweep's figure; drawn in post/plots.py with the other figures."""
    from ..post.plots import sweep_figure as figure

    return figure(result)


def sweep_table(result: dict) -> str:
    lines = [f"{result['sweep']}", f"  {'case':<28} {'pantograph':<12} {'mean':>7} {'sigma':>7} {'max':>7} {'min':>7} "
             f"{'loss %':>7} {'uplift':>7}  run"]
    for c in result["cases"]:
        run = "resumed" if c["resumed"] else "%.1f s" % c["wall_time_s"]
        for p in c["pantographs"]:
            st = {k: (float("nan") if v is None else v) for k, v in p["stats"].items()}  # JSON has no NaN
            up = float("nan") if c["uplift_max_mm"] is None else c["uplift_max_mm"]
            lines.append(f"  {c['name'][:28]:<28} {p['name']:<12} {st['mean_N']:7.1f} {st['std_N']:7.1f} "
                         f"{st['max_N']:7.1f} {st['min_N']:7.1f} {st['contact_loss_pct']:7.2f} {up:5.1f} mm"
                         f"  {run}")
    return "\n".join(lines)
