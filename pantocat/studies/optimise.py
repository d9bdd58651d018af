"""Design optimisation: design variables (parameter paths with bounds) of a simulation, an
objective on the contact-force statistics, constraints as penalties, a budget of runs, solved by
scipy's differential evolution whose population is evaluated on the Dask engine.

    name: ...
    simulation: head-suspension-300kmh.yaml
    variables:
      - {path: pantograph.head_suspension.stiffness, bounds: ['100 N/m', '3500 N/m']}
    objective: std_N                      # or max_N, {weighted: {std_N: 1, max_N: 0.2}}, en50367
    constraints:
      mean_force: {target: 169 N, tolerance: 1 %}
      contact_loss: true                  # no contact loss in the analysed section
      piston_range: 30 mm                 # |stroke| of every head suspension within this
      hard_stop: true                     # no head suspension reaches its hard stop
    penalty: 100 N                        # added to the objective per unit of violation
    budget: 40                            # number of simulations
    seed: 1

Every evaluation is a result folder ``evaluations/<hash>`` (written by the worker, resumed by
:func:`pantocat.studies.run.cached_summary`), so a rerun with the same seed walks the same
population and reuses every finished run. ``optimisation.json`` is rewritten (atomically) after
each generation: ``evaluations`` in the order run, ``best``.
"""
from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..config.fields import Reader, load_yaml_file
from ..config.pantograph import pantograph_mapping
from ..config.registry import resolve
from ..config.simulation import SimulationConfig, load_simulation
from ..units import UnitError, parse_quantity
from ..errors import ConfigError
from ..pantograph import kind_of
from .parameters import apply_all, check_path, unit_of

OBJECTIVES = ("std_N", "max_N", "stat_max_N", "en50367")
EN50367_AC_MAX_N = 350.0   # EN 50367: maximum contact force for AC lines at speeds above 200 km/h


@dataclass(frozen=True)
class Variable:
    path: str
    low: float          # SI
    high: float         # SI
    unit: str


@dataclass(frozen=True)
class Constraints:
    mean_target: float | None = None   # N
    mean_tolerance: float = 0.01       # fraction
    contact_loss: bool = False
    piston_range: float | None = None  # m
    hard_stop: bool = False


@dataclass(frozen=True)
class Optimisation:
    name: str
    file: str
    base: SimulationConfig
    variables: tuple[Variable, ...]
    objective: str | dict[str, float]
    constraints: Constraints
    penalty: float
    budget: int
    seed: int
    population: int


def load_optimisation(path: str | Path) -> Optimisation:
    file = str(path)
    r = Reader(file, load_yaml_file(path))
    name = r.string("name", default=Path(path).stem)
    r.string("description", default="")
    sim_name = r.string("simulation")
    raw_variables = []
    for v in r.sections("variables"):
        p = v.string("path")
        b = v.data.get("bounds") if v.has("bounds") else None
        v.finish()
        if not (isinstance(b, list) and len(b) == 2):
            v.error("bounds", "expected [low, high] with units")
        elif p:
            raw_variables.append((v, p, b))
    objective: Any = r.data.get("objective", "std_N") if r.has("objective") else "std_N"
    if isinstance(objective, dict):
        w = objective.get("weighted") if set(objective) == {"weighted"} else None
        if not isinstance(w, dict) or not w or not all(k in ("std_N", "max_N", "stat_max_N", "mean_N") and
                                                       isinstance(x, (int, float)) for k, x in w.items()):
            r.error("objective", "expected {weighted: {std_N: 1, max_N: 0.2}} (keys std_N, max_N, stat_max_N, mean_N)")
        else:
            objective = {k: float(x) for k, x in w.items()}
    elif objective not in OBJECTIVES:
        r.error("objective", f"got {objective!r}; allowed: {', '.join(OBJECTIVES)} or {{weighted: {{...}}}}")
    c = r.section("constraints", required=False)
    constraints = Constraints()
    if c is not None:
        mf = c.section("mean_force", required=False)
        target, tol = None, 0.01
        if mf is not None:
            target = mf.quantity("target", "N", positive=True)
            tol = mf.quantity("tolerance", "1", default=0.01, positive=True)
            mf.finish()
        constraints = Constraints(target, tol, c.flag("contact_loss", default=False),
                                  c.quantity("piston_range", "m", default=None, positive=True),
                                  c.flag("hard_stop", default=False))
        c.finish()
    penalty = r.quantity("penalty", "N", default=100.0, positive=True)
    budget = r.integer("budget")
    if r.has("budget") and isinstance(r.data.get("budget"), int) and budget < 1:
        r.error("budget", f"must be at least 1 simulation, got {budget}")
    seed = r.integer("seed", default=1, minimum=0)
    population = r.integer("population", default=0, minimum=0)
    r.finish()
    r.raise_if_problems()
    base = load_simulation(resolve(sim_name, "study", path, file, "simulation"))
    variables = _read_variables(base, raw_variables, r)
    # every corner of the box must make a valid model (e.g. a working zone inside the stroke)
    for corner in ([v.low for v in variables], [v.high for v in variables]):
        apply_all(base, as_parameters(variables, corner), file, "variables")
    n = len(variables)
    pop = population or min(budget, max(5, 3 * n))
    return Optimisation(name, file, base, tuple(variables), objective, constraints, penalty, budget, seed, pop)


def _read_variables(base: SimulationConfig, raw: list, r: Reader) -> list[Variable]:
    """Design variables checked against the loaded simulation: the path first (unknown paths name
    the fields allowed there), then its unit, then the bounds."""
    out = []
    for v, p, b in raw:
        try:
            check_path(base, p, v.file, v.key_path("path"))
        except ConfigError as exc:
            r.problems.extend(exc.problems)
            continue
        unit = unit_of(p)
        if unit is None:
            v.error("path", f"no unit is known for '{p}', so it cannot be a design variable")
            continue
        try:
            lo, hi = parse_quantity(b[0], unit), parse_quantity(b[1], unit)
        except UnitError as exc:
            v.error("bounds", str(exc))
            continue
        if not lo < hi:
            v.error("bounds", f"low must be below high, got {b[0]} to {b[1]}")
            continue
        out.append(Variable(p, lo, hi, unit))
    r.raise_if_problems()
    return out


def as_parameters(variables, x) -> dict[str, str]:
    """Parameter paths and values with their SI units (what a case folder records)."""
    return {v.path: f"{float(xi)!r} {v.unit}" for v, xi in zip(variables, x)}


def evaluation_folder(out: Path, params: dict[str, str]) -> Path:
    key = hashlib.sha1(json.dumps(params, sort_keys=True).encode()).hexdigest()[:12]
    return out / "evaluations" / key


def objective_value(opt: Optimisation, summary: dict, design: dict[str, float]) -> tuple[float, dict]:
    """(penalised objective, parts) from one run's summary (first pantograph); ``design``: the
    design variables' SI values by path."""
    p = summary["pantographs"][0]
    st = p["stats"]
    if isinstance(opt.objective, dict):
        f = sum(w * st[k] for k, w in opt.objective.items())
    elif opt.objective == "en50367":
        f = st["std_N"]
    else:
        f = st[opt.objective]
    c = opt.constraints
    violations = {}
    target = c.mean_target if c.mean_target is not None else p["expected_mean_N"]
    if c.mean_target is not None:
        violations["mean_force_pct"] = max(0.0, abs(st["mean_N"] - target) / target - c.mean_tolerance) * 100
    if c.contact_loss:
        violations["contact_loss_pct"] = st["contact_loss_pct"]
    strokes = [rng for k, rng in p.get("signal_ranges", {}).items() if k.endswith("_head_stroke_m")]
    umax = max((max(abs(a), abs(b)) for a, b in strokes), default=0.0)
    if c.piston_range is not None:
        violations["piston_range_mm"] = max(0.0, umax - c.piston_range) * 1e3
    if c.hard_stop:
        stops = _hard_stops(opt.base.pantographs[0].model, design)
        if stops:
            violations["hard_stop_mm"] = max(0.0, umax - min(stops)) * 1e3
    if opt.objective == "en50367":
        violations["en50367_max_N"] = max(0.0, st["max_N"] - EN50367_AC_MAX_N)
        violations["en50367_stat_min_N"] = max(0.0, -st["stat_min_N"])
    total = f + opt.penalty * sum(violations.values())
    return float(total), {"raw_objective": float(f), "violations": violations, "max_head_stroke_m": umax}


def _hard_stops(model, design: dict[str, float]) -> list[float]:
    """The hard stop (m) of each head suspension that has one, as the design sets it."""
    seats = kind_of(model).head_suspensions(model)
    return [design.get(f"pantograph.{seat.path}.stroke", seat.suspension.hard_stop)
            for seat in seats if seat.suspension.hard_stop is not None]


def optimise(opt: Optimisation, out: str | Path, engine=None, log=None) -> dict:
    """Differential evolution over the box, ``opt.budget`` simulations at most (population x
    generations); returns (and writes) ``optimisation.json``."""
    from .study_cost import check_study

    check_study([opt.base], opt.budget, engine.workers if engine is not None else 1, out, opt.file, "budget")
    from scipy.optimize import differential_evolution
    from scipy.stats import qmc

    from ..post.output import write_json
    from .engine import map_cases

    out = Path(out)
    lo = np.array([v.low for v in opt.variables])
    hi = np.array([v.high for v in opt.variables])
    evaluations: list[dict] = []

    def evaluate(xs: list[np.ndarray]) -> list[float]:
        xs = [np.clip(np.asarray(x, float), lo, hi) for x in xs]
        params = [as_parameters(opt.variables, x) for x in xs]
        cases = [(apply_all(opt.base, p, opt.file, "variables").with_changes(name=f"{opt.name}: evaluation"),
                  evaluation_folder(out, p)) for p in params]
        results = map_cases(cases, engine)
        values = []
        for x, p, (summary, resumed), (_, folder) in zip(xs, params, results, cases):
            value, parts = objective_value(opt, summary, {v.path: float(xi) for v, xi in zip(opt.variables, x)})
            evaluations.append({"parameters": p, "objective": value, **parts, "resumed": resumed,
                                "folder": str(folder.relative_to(out)),
                                "stats": summary["pantographs"][0]["stats"]})
            values.append(value)
        write_json(out / "optimisation.json", _result(opt, evaluations))
        if log is not None:
            best = min(e["objective"] for e in evaluations)
            log(f"{len(evaluations)}/{opt.budget} evaluations, best objective {best:.3f}")
        return values

    n = len(opt.variables)
    pop = min(opt.population, opt.budget)
    init = qmc.scale(qmc.LatinHypercube(d=n, seed=opt.seed).random(pop), lo, hi)
    if pop < 5 or opt.budget < 2 * pop:  # too small for a generation of DE: the sample is the study
        evaluate(list(init))
    else:
        generations = opt.budget // pop - 1
        differential_evolution(lambda x: evaluate([x])[0], list(zip(lo, hi)), init=init, maxiter=generations,
                               popsize=1, seed=opt.seed, polish=False, updating="deferred", tol=0.0,
                               workers=lambda f, xs: evaluate(list(xs)))
    result = _result(opt, evaluations)
    write_json(out / "optimisation.json", result)
    return result


def _result(opt: Optimisation, evaluations: list[dict]) -> dict:
    best = min(evaluations, key=lambda e: e["objective"]) if evaluations else None
    return {"optimisation": opt.name, "file": opt.file, "objective": opt.objective, "budget": opt.budget,
            "population": opt.population, "variables": [{"path": v.path, "bounds": [v.low, v.high], "unit": v.unit}
                                                        for v in opt.variables],
            "evaluations": evaluations,
            "best": {"parameters": best["parameters"], "objective": best["objective"], "stats": best["stats"]}
            if best else None}


def best_pantograph_yaml(opt: Optimisation, result: dict) -> str:
    """The pantograph file of the best design: the base model's YAML (a variant merged with its
    bases, so the file stands alone) with the varied values replaced (provenance: the optimisation)."""
    import yaml

    model = opt.base.pantographs[0].model
    data = pantograph_mapping(model.file)
    source = f"optimised by {Path(opt.file).name} ({result['optimisation']})"
    kind = kind_of(model)
    for path, value in result["best"]["parameters"].items():
        parts = path.split(".")
        if parts[0] != "pantograph":
            continue
        parts = ["pantograph"] + kind.file_keys(model, parts[1:])
        node = data
        for k in parts[1:-1]:
            if isinstance(node, list):
                node = next(item for item in node if item.get("name") == k)
            else:
                node = node[k]
        key = parts[-1]
        si, unit = value.split(" ", 1)
        node[key] = {"value": f"{float(si):.6g} {unit}", "provenance": "assumed", "source": source}
    data["name"] = f"{data.get('name', model.name)} (optimised)"
    return yaml.safe_dump(data, sort_keys=False, allow_unicode=True)


def figures(result: dict):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ev = result["evaluations"]
    obj = np.array([e["objective"] for e in ev])
    fig1, ax = plt.subplots(figsize=(7, 4))
    ax.plot(np.arange(1, len(obj) + 1), obj, ".", color="grey", label="evaluation")
    ax.plot(np.arange(1, len(obj) + 1), np.minimum.accumulate(obj), "-", color="C0", label="best so far")
    ax.set_xlabel("evaluation")
    ax.set_ylabel("objective (penalised) [N]")
    ax.grid(alpha=0.3)
    ax.legend()
    fig1.tight_layout()
    fig2, ax2 = plt.subplots(figsize=(6, 4.5))
    sig = [e["stats"]["std_N"] for e in ev]
    fmax = [e["stats"]["max_N"] for e in ev]
    feasible = [not any(v > 0 for v in e["violations"].values()) for e in ev]
    ax2.scatter([s for s, f in zip(sig, feasible) if f], [m for m, f in zip(fmax, feasible) if f], s=14, label="feasible")
    ax2.scatter([s for s, f in zip(sig, feasible) if not f], [m for m, f in zip(fmax, feasible) if not f], s=14,
                marker="x", color="C3", label="violates a constraint")
    b = result["best"]
    ax2.scatter([b["stats"]["std_N"]], [b["stats"]["max_N"]], s=80, facecolors="none", edgecolors="k", label="best")
    ax2.set_xlabel("sigma of the contact force [N]")
    ax2.set_ylabel("F_max [N]")
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=8)
    fig2.tight_layout()
    return fig1, fig2
