"""Each example in studies/ doubles as a test: every file is loaded and run over a short stretch
with its own solver, and the mean contact force of every pantograph is checked against its force
balance (static uplift plus aerodynamic force). The full-length runs are the validation tests."""
from dataclasses import replace

import numpy as np
import pytest
import yaml

from pantocat.config.pantograph import pantograph_mapping
from pantocat.config.simulation import SimulationConfig, load_simulation
from pantocat.pantograph import mean_contact_force
from pantocat.solver.registry import simulate
from pantocat.studies.optimise import load_optimisation
from pantocat.studies.sweep import load_sweep
from pantocat.studies.validation import load_validation
from tests.conftest import STUDIES
from tests.studies.test_optimise import SHIPPED_OPTIMISATIONS

STRETCH = 20.0  # m per pantograph: past a dropper or two at 300 km/h


def kind(path) -> str:
    data = yaml.safe_load(path.read_text())
    if data.get("study") in ("switch", "switch-map"):
        return data["study"]
    if "variables" in data:
        return "optimisation"
    if "cases" in data and all(isinstance(c, dict) and "ranges" in c for c in data["cases"]):
        return "validation"
    if "simulation" in data:
        return "sweep"  # one parameter, a grid or named cases
    return "simulation"


def simulations(path) -> list[SimulationConfig]:
    """The simulations a study file stands for: itself, its cases, or its base design."""
    k = kind(path)
    if k == "optimisation":
        return [load_optimisation(path).base]
    if k == "sweep":
        return list(load_sweep(path).cases)
    if k == "validation":
        return [c.simulation for c in load_validation(path).cases]
    return [load_simulation(path)]


def short(cfg: SimulationConfig) -> SimulationConfig:
    starts = [p.start for p in cfg.pantographs]
    lead = max(starts)
    # analyse the lead pantograph's stretch only, past its first metres
    return replace(cfg, distance=STRETCH, output=replace(cfg.output, solution_file=False),
                   analysis=replace(cfg.analysis, section=(lead + 0.3 * STRETCH, lead + STRETCH)))


def _long_line(path) -> bool:
    """A study on a line of more than 1 km: its first static solve alone costs seconds."""
    from pantocat.config.catenary import load_catenary

    name = yaml.safe_load(path.read_text()).get("catenary")
    line = (path.parent / name).resolve() if isinstance(name, str) else None
    return line is not None and line.is_file() and load_catenary(line).length > 1000.0


def _tiered(path):
    """Studies with flexible (Craig-Bampton) bodies build finite-element models (about a minute per
    body on a first run), studies on the long lines solve a static state of 1 200 m: the extended
    tier, like the other FE builds. A sweep's pantographs are its simulation file's and its cases'
    (``parameters: {pantograph: ...}``)."""
    data = yaml.safe_load(path.read_text())
    placements = [(path, p) for p in data.get("pantographs", [])]
    if kind(path) == "sweep":
        base = path.parent / data["simulation"]
        placements += [(base, p) for p in yaml.safe_load(base.read_text()).get("pantographs", [])]
        placements += [(path, {"model": c["parameters"]["pantograph"]}) for c in data.get("cases", [])
                       if isinstance(c, dict) and "pantograph" in (c.get("parameters") or {})]
    flexible = any(b.get("kind") == "flexible" for study, p in placements for b in _pantograph_bodies(study, p))
    return pytest.param(path, marks=pytest.mark.extended) if flexible or _long_line(path) else path


def _pantograph_bodies(study, placement) -> list:
    model = (study.parent / placement.get("model", "")).resolve() if isinstance(placement, dict) else None
    if model is None or not model.is_file():
        return []
    return pantograph_mapping(model).get("bodies", []) or []   # a variant merged with its base


SIMULATION_FILES = [p for p in sorted(STUDIES.glob("*.yaml")) if kind(p) not in ("switch", "switch-map")]
def _on_catenary(path) -> bool:
    """A crossed switch on a full catenary: tests/studies/test_switch_crossing.py runs it on a short line."""
    line = yaml.safe_load((path.parent / yaml.safe_load(path.read_text())["catenary"]).read_text())
    return (line.get("main_wire") or {}).get("model") == "catenary"


SWITCH_FILES = [p for p in sorted(STUDIES.glob("*.yaml")) if kind(p) == "switch" and not _on_catenary(p)]
MAP_FILES = [p for p in sorted(STUDIES.glob("*.yaml")) if kind(p) == "switch-map"]


def _switch_tiered(path):
    """A multibody pantograph under the switch (a linkage of 3D bodies, flexible ones too): extended."""
    multibody = "multibody" in yaml.safe_load(path.read_text())["pantograph"]
    if "flexible-full" in path.stem:  # ~2-5 min: the validation tier (README)
        return pytest.param(path, marks=pytest.mark.validation)
    return pytest.param(path, marks=pytest.mark.extended) if multibody else path


@pytest.mark.parametrize("path", [_switch_tiered(p) for p in SWITCH_FILES], ids=lambda p: p.stem)
def test_switch_study_file_runs_the_first_contact_with_the_horn(path):
    from pantocat.config.switch import load_switch_study
    from pantocat.pantograph import kind_of
    from pantocat.studies.switch import run_switch
    study = load_switch_study(path)
    # the wire reaches the horn at x ~ 8.2 m on the lumped head, ~ 6.5 m on the multibody bow (its horns fall further)
    start = 6.3 if kind_of(study.pantograph).linkage else 7.9
    w = run_switch(replace(study, start=start, end=start + 0.6))["switch"]
    assert w["first_contact"] is not None and "horn" in w["first_contact"]["part"]
    assert w["warnings"] == []


@pytest.mark.parametrize("path", MAP_FILES, ids=lambda p: p.stem)
def test_switch_map_file_has_its_cases_within_the_cost_guard(path):
    from pantocat.config.switch import load_switch_map
    from pantocat.studies.switch_map import check_map_cost, map_cases_of
    m = load_switch_map(path)
    cases = map_cases_of(m)
    assert len(cases) >= 15 and check_map_cost(m, cases, 2) > 0


# an optimisation file's base design is run (and evaluated twice) on a short stretch by
# tests/studies/test_optimise.py::test_shipped_optimisations_load_and_evaluate_on_a_short_stretch
RUN_FILES = [p for p in SIMULATION_FILES if p.stem not in SHIPPED_OPTIMISATIONS]


@pytest.mark.parametrize("path", [_tiered(p) for p in RUN_FILES], ids=lambda p: p.stem)
def test_study_file_runs_a_short_stretch_with_its_own_solver(path):
    cfgs = simulations(path)
    assert cfgs, f"{path.name} stands for no simulation"
    cfg = short(cfgs[-1])  # the last case: the fastest in the shipped sweeps and validation
    r = simulate(cfg)
    assert r.config.solver.mode == cfgs[-1].solver.mode
    for p in cfg.pantographs:
        f = r.total_force(p.name)
        expected = mean_contact_force(p.model, cfg.speed)
        assert np.all(np.isfinite(f)) and np.min(f) >= 0.0
        # a short stretch is not a whole span: the mean is near, not at, the force balance
        assert abs(np.mean(f) / expected - 1.0) < 0.15, (p.name, float(np.mean(f)), expected)
