"""``pantocat check FILE...``: read any pantocat file as a run would, report every problem at once,
and say in a few lines what the file describes; nothing is built or simulated.

A file's kind follows from its keys (:func:`kind_of`); it is read by that kind's reader
(a pantograph variant merged with its bases first), a simulation also through the run's cost
estimate, so that a file ``check`` passes is one ``pantocat run`` starts.
"""
from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Mapping

from ..config.fields import load_yaml_file
from ..config.pantograph import PANTOGRAPH_READERS
from ..errors import ConfigError, Problem

if TYPE_CHECKING:
    from ..config.catenary import CatenaryModel
    from ..config.pantograph_base import PantographModel
    from ..config.simulation import SimulationConfig
    from ..config.switch import SwitchLine, SwitchStudy


@dataclass
class Checked:
    """One file's verdict: its kind, its problems (empty: fine) and the summary lines."""

    file: str
    kind: str = ""
    problems: list[Problem] = field(default_factory=list)
    summary: list[str] = field(default_factory=list)


def _provenance(prov: dict) -> str:
    counts = Counter(p.label for p in prov.values())
    return ", ".join(f"{counts[k]} {k}" for k in ("published", "secondary", "assumed") if counts[k]) or "none"


def catenary_summary(cat: CatenaryModel) -> list[str]:
    spans = Counter(cat.span_lengths)
    span_text = " + ".join(f"{n} x {length:g} m" for length, n in spans.items())
    lines = [f"{cat.name}: {cat.type} line, {len(cat.span_lengths)} spans ({span_text}), {cat.length:g} m",
             f"contact wire {cat.contact_wire.tension / 1e3:g} kN, {cat.contact_wire.mass_per_length:g} kg/m, "
             f"wave speed {cat.contact_wire.wave_speed * 3.6:.0f} km/h"]
    if cat.messenger_wire is not None:
        drop = [len(p) for p in cat.dropper_positions]
        lines.append(f"messenger {cat.messenger_wire.tension / 1e3:g} kN, {cat.messenger_wire.mass_per_length:g} kg/m; "
                     f"encumbrance {cat.encumbrance:g} m; {min(drop)}-{max(drop)} droppers per span")
    lines.append(f"stagger up to {cat.stagger * 1e3:.0f} mm (3D); elements {cat.element_length:g} m; "
                 f"provenance: {_provenance(cat.provenance)}")
    return lines


def pantograph_summary(model: PantographModel, chain: tuple[str, ...] = ()) -> list[str]:
    lines = [f"{model.name}: {model.type}, strips {', '.join(s.name for s in model.strips)}, "
             f"static uplift {model.static_uplift:g} N"]
    if len(chain) > 1:
        lines.append("variant of " + " -> ".join(Path(c).name for c in chain[1:]))
    from ..pantograph import kind_of as pantograph_kind  # Exudyn: imported when a pantograph is checked

    lines += pantograph_kind(model).summary(model)
    lines.append(f"provenance: {_provenance(model.provenance)}")
    return lines


def simulation_summary(cfg: SimulationConfig) -> list[str]:
    from ..solver.cost import estimate_cost

    lo, hi = cfg.section()
    lines = [f"{cfg.name}: {cfg.speed * 3.6:.0f} km/h, {cfg.travel():g} m ({cfg.duration:.2f} s), "
             f"{cfg.dimensions}D, solver {cfg.solver.mode} ({cfg.solver.wire_model}, {cfg.solver.time_step * 1e3:g} ms), "
             f"analysis {lo:g}-{hi:g} m"]
    lines += ["catenary " + catenary_summary(cfg.catenary)[0]]
    for p in cfg.pantographs:
        lines.append(f"pantograph '{p.name}' at {p.start:g} m: {Path(p.model.file).name} ({p.model.type}, "
                     f"{p.model.static_uplift:g} N)")
    lines.append(f"estimated cost: {estimate_cost(cfg).text()}")
    if cfg.realtime is not None:
        rt = cfg.realtime
        lines.append(f"realtime: {rt.rate:g} Hz ({rt.period * 1e3:g} ms steps), rig measures the {rt.drive}, waits "
                     f"{rt.wait_time * 1e3:g} ms for it, bridges {rt.bridge_steps} missing messages, delay compensation "
                     + (f"{rt.compensation * 1e3:g} ms" if rt.compensation > 0 else "off"))
    return lines


def switch_line_summary(line: SwitchLine) -> list[str]:
    side = "right" if line.side > 0 else "left"
    return [f"{line.name}: switch, turnout wire from the {side} over {line.line_length:g} m, crossing at "
            f"{line.crossing:g} m, {math.degrees(line.horizontal_incidence):g} deg in plan, "
            f"{math.degrees(line.vertical_incidence):g} deg in elevation, {line.landing_height * 1e3:g} mm above "
            f"the main wire",
            (f"main wire: the contact wire of {line.main_wire.model.name}, crossed at {line.main_wire.crossing_at:g} m"
             if line.on_catenary else
             f"main wire rigid at {line.main_wire.lateral_position:g} m, {line.main_wire.static_force:g} N") + "; turnout "
            f"wire {line.turnout_wire.tension / 1e3:g} kN, {line.turnout_wire.mass_per_length:g} kg/m, elements "
            f"{line.element_length:g} m (3D); provenance: {_provenance(line.provenance)}"]


def switch_study_summary(study: SwitchStudy) -> list[str]:
    return [f"{study.name}: {study.speed * 3.6:.0f} km/h from {study.start:g} to {study.end:g} m, time step "
            f"{study.time_step * 1e3:g} ms, 3D",
            "catenary " + switch_line_summary(study.line)[0],
            f"pantograph {Path(study.pantograph.file).name} ({study.pantograph.type}), horn tube "
            f"{study.pantograph.horn_profile.tube_radius * 1e3:g} mm"]


def switch_map_summary(path: str) -> list[str]:
    """A switch map: its cases and the cost guard's estimate (refused beyond the study limit)."""
    from ..config.switch import load_switch_map
    from .switch_map import check_map_cost, map_cases_of

    m = load_switch_map(path)
    cases = map_cases_of(m)
    seconds = check_map_cost(m, cases, 1)
    axes = "; ".join(f"{k} {len(v)} values" for k, v in m.axes)
    return [f"{m.name}: {len(cases)} cases ({len(m.pantographs)} pantograph(s) x {len(m.preloads)} preload(s) x "
            f"{axes}), ~{seconds / 3600:.2f} h on one worker (estimate)"] + switch_study_summary(m.base)[1:]


def _study_summary(study) -> list[str]:
    if hasattr(study, "variables"):   # an optimisation
        lines = [f"{study.name}: from {Path(study.base.file).name}, budget {study.budget} runs, population "
                 f"{study.population}, objective {study.objective}"]
        return lines + [f"variable {v.path}: {v.low:g} to {v.high:g} {v.unit}" for v in study.variables]
    if hasattr(study, "sigma"):       # a tolerance Monte Carlo
        return [f"{study.name}: {study.cases} cases from {Path(study.base.file).name}, seed {study.seed}",
                "tolerances " + ", ".join(f"{k} {v * 1e3:g} mm" for k, v in study.sigma.items())]
    if hasattr(study, "cases_"):      # a sweep
        names = [c.name for c in study.cases_]
        return [f"{study.name}: {len(names)} cases from {Path(study.cases[0].file).name}",
                "cases " + ", ".join(names[:8]) + (", ..." if len(names) > 8 else "")]
    return [f"{study.name}: {len(study.cases)} cases"] + [
        f"{Path(c.simulation.file).name}: {', '.join(c.ranges)}" for c in study.cases]


def _read(kind: str, path: str) -> list[str]:
    """Read ``path`` as ``kind`` (raises ConfigError) and return its summary."""
    if kind == "catenary" and load_yaml_file(path).get("type") == "switch":
        from ..config.switch import load_switch_line
        return switch_line_summary(load_switch_line(path))
    if kind == "catenary":
        from ..config.catenary import load_catenary
        return catenary_summary(load_catenary(path))
    if kind == "switch":
        from ..config.switch import load_switch_study
        return switch_study_summary(load_switch_study(path))
    if kind == "switch-map":
        return switch_map_summary(path)
    if kind == "pantograph":
        from ..config.pantograph import read_pantograph
        from ..config.registry import KINDS
        from ..config.variants import load_resolved
        resolved = load_resolved(path, KINDS["pantograph"])   # as load_pantograph, the chain kept
        try:
            return pantograph_summary(read_pantograph(resolved.data, path), resolved.chain)
        except ConfigError as exc:
            raise resolved.explain(exc) from None
    if kind == "simulation":
        from ..config.simulation import load_simulation
        from ..solver.cost import check_cost
        cfg = load_simulation(path)
        check_cost(cfg)   # pantocat run refuses these before anything is written
        return simulation_summary(cfg)
    return _study_summary(_STUDY_LOADERS[kind]()(path))


def _loader(module: str, name: str) -> Callable[[], Callable[[str], Any]]:
    def load() -> Callable[[str], Any]:
        import importlib
        return getattr(importlib.import_module(f"pantocat.studies.{module}"), name)
    return load


_STUDY_LOADERS = {"sweep": _loader("sweep", "load_sweep"), "optimisation": _loader("optimise", "load_optimisation"),
                  "validation": _loader("validation", "load_validation"),
                  "tolerance": _loader("tolerance", "load_tolerance")}


def kind_of(data: Mapping) -> str:
    """The file kind of a mapping, from the keys only that kind has."""
    if "variant_of" in data or data.get("type") in PANTOGRAPH_READERS or "masses" in data or "bodies" in data:
        return "pantograph"
    if "spans" in data or "contact_wire" in data or data.get("type") == "switch":
        return "catenary"
    if data.get("study") == "switch":
        return "switch"
    if data.get("study") == "switch-map":
        return "switch-map"
    if "tolerances" in data:
        return "tolerance"
    if "variables" in data:
        return "optimisation"
    if "cases" in data and "simulation" not in data:
        return "validation"
    if "simulation" in data:
        return "sweep"
    return "simulation"


def check_file(path: str | Path) -> Checked:
    """Read one file; every problem it has is in ``problems``."""
    out = Checked(str(path))
    try:
        out.kind = kind_of(load_yaml_file(path))
        out.summary = _read(out.kind, str(path))
    except ConfigError as exc:
        out.problems = list(exc.problems)
    return out


def report(checked: Checked) -> str:
    """What ``pantocat check`` prints for one file."""
    if not checked.problems:
        return "\n".join([f"{checked.file}: ok ({checked.kind})"] + [f"  {line}" for line in checked.summary])
    n = len(checked.problems)
    lines = [f"{checked.file}: {n} problem{'s' if n > 1 else ''}" + (f" ({checked.kind})" if checked.kind else "")]
    for p in checked.problems:
        where = p.path or "(file)"
        lines.append(f"  - {where}: {p.message}" if p.file == checked.file else f"  - {p}")
    return "\n".join(lines)


def check_command(files: list[str]) -> int:
    """``pantocat check``: every file's report; 0 when all are fine, else 2."""
    results = [check_file(f) for f in files]
    code = 2 if any(c.problems for c in results) else 0
    try:
        print("\n".join(report(c) for c in results), flush=True)
    except BrokenPipeError:   # `pantocat check ... | head`: the reader left; the verdict stands
        import os
        import sys
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    return code
