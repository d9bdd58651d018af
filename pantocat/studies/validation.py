"""Validation studies: simulations checked against acceptance ranges (EN 50318)."""
from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable

from ..config.fields import Reader, load_yaml_file
from ..config.registry import resolve
from ..config.simulation import SimulationConfig, load_simulation, with_mode

# the quantities a range may be given for (post/summary.QUANTITIES), with their units; not imported
# from post: reading a validation file (pantocat check) then needs no solver or pantograph module
UNITS = {"mean_N": "N", "std_N": "N", "stat_max_N": "N", "stat_min_N": "N", "max_N": "N", "min_N": "N",
         "contact_loss_pct": "%", "uplift_max_mm": "mm"}


@dataclass(frozen=True)
class ValidationCase:
    simulation: SimulationConfig
    ranges: dict[str, tuple[float, float]]


@dataclass(frozen=True)
class ValidationStudy:
    name: str
    file: str
    source: str
    cases: tuple[ValidationCase, ...]


def load_validation(path: str | Path) -> ValidationStudy:
    data = load_yaml_file(path)
    r = Reader(str(path), data)
    name = r.string("name")
    r.choice("provenance", ("published", "secondary", "assumed"))
    source = r.string("source", default="")
    cases = []
    for c in r.sections("cases"):
        sim_name = c.string("simulation")
        rr = c.section("ranges")
        ranges = {}
        if rr is not None:
            for q in UNITS:
                if rr.has(q):
                    vals = rr.data[q]
                    if not (isinstance(vals, list) and len(vals) == 2 and all(isinstance(v, (int, float)) for v in vals)
                            and vals[0] <= vals[1]):
                        rr.error(q, "expected [low, high] with low <= high")
                    else:
                        ranges[q] = (float(vals[0]), float(vals[1]))
            rr.finish()
        c.finish()
        if sim_name:
            cases.append((c, sim_name, ranges))
    r.finish()
    r.raise_if_problems()
    loaded = tuple(ValidationCase(load_simulation(resolve(s, "study", path, str(path), c.key_path("simulation"))), rg)
                   for c, s, rg in cases)
    return ValidationStudy(name, str(path), source, loaded)


def with_solver_mode(study: ValidationStudy, mode: str) -> ValidationStudy:
    """The same study run by another solver (``fast``: the fast solver, tensioned-beam wires)."""
    return replace(study, cases=tuple(replace(c, simulation=c.simulation.with_changes(
        solver=with_mode(c.simulation.solver, mode))) for c in study.cases))


def check(summary: dict, ranges: dict[str, tuple[float, float]], pantograph: int = 0) -> list[dict]:
    """Quantity rows {name, value, range, pass} for one simulated case."""
    values = dict(summary["pantographs"][pantograph]["stats"])
    values["uplift_max_mm"] = summary["uplift_max_mm"]
    rows = []
    for q, (lo, hi) in ranges.items():
        v = values[q]
        rows.append({"name": q, "value": v, "range": [lo, hi], "unit": UNITS[q],
                     "pass": v is not None and bool(lo - 1e-9 <= v <= hi + 1e-9)})
    return rows


def run_validation(study: ValidationStudy, out: str | Path | None = None,
                   progress: Callable[[int, float, float], None] | None = None, engine=None) -> dict:
    """Run every case (results per case in ``out/<speed>kmh`` if ``out``) and compare; with an
    ``engine`` (:class:`pantocat.studies.engine.Engine`) the cases run on its Dask cluster.

    A case whose folder already holds a complete result of the same configuration (summary.json is
    written last, atomically) is not run again: an interrupted study resumes where it stopped."""
    from .engine import map_cases
    from .run import simulate
    from ..post.summary import summarize

    if out is not None:
        folders = [Path(out) / f"{case.simulation.speed * 3.6:.0f}kmh" for case in study.cases]
        summaries = [s for s, _ in map_cases([(c.simulation, f) for c, f in zip(study.cases, folders)], engine, progress)]
    else:
        summaries = []
        for i, case in enumerate(study.cases):
            cb = (lambda i: (lambda t, x: progress(i, t, x)))(i) if progress else None
            summaries.append(summarize(simulate(case.simulation, cb)))
    cases = []
    for case, summary in zip(study.cases, summaries):
        cases.append({"speed_kmh": summary["speed_kmh"], "simulation": case.simulation.file,
                      "quantities": check(summary, case.ranges), "wall_time_s": summary["wall_time_s"]})
    return {"study": study.name, "source": study.source, "cases": cases,
            "all_pass": all(q["pass"] for c in cases for q in c["quantities"])}


def validation_table(result: dict) -> str:
    lines = [f"{result['study']} ({result['source']})"]
    for c in result["cases"]:
        lines.append(f"  {c['speed_kmh']:.0f} km/h")
        lines.append(f"    {'quantity':<18} {'value':>9} {'range':>16}  pass")
        for q in c["quantities"]:
            rng = f"{q['range'][0]:g} - {q['range'][1]:g} {q['unit']}"
            lines.append(f"    {q['name']:<18} {q['value']:9.2f} {rng:>16}  {'yes' if q['pass'] else 'NO'}")
    lines.append(f"  all pass: {'yes' if result['all_pass'] else 'no'}")
    return "\n".join(lines)


def validation_markdown(result: dict) -> str:
    """The validation table as Markdown (docs/validation.md embeds it)."""
    lines = []
    for c in result["cases"]:
        lines += [f"**{c['speed_kmh']:.0f} km/h**", "", "| quantity | value | range | pass |", "|---|---:|---:|:---:|"]
        for q in c["quantities"]:
            lines.append(f"| {q['name']} | {q['value']:.2f} {q['unit']} | {q['range'][0]:g} – {q['range'][1]:g} "
                         f"{q['unit']} | {'yes' if q['pass'] else '**no**'} |")
        lines.append("")
    lines.append(f"All pass: **{'yes' if result['all_pass'] else 'no'}**")
    return "\n".join(lines)
