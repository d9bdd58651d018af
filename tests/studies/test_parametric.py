"""Parametric studies by parameter path: grids, named cases, clear errors; the shipped
head-suspension case study run on a short stretch."""
import json
from dataclasses import replace

import pytest
import yaml

from pantocat.config.simulation import load_simulation
from pantocat.errors import ConfigError
from pantocat.studies.parameters import apply
from pantocat.studies.sweep import load_sweep, run_sweep
from tests.conftest import MODELS, STUDIES, tiny_simulation


def test_paths_reach_nested_fields_named_items_and_whole_models(tmp_path):
    cfg = load_simulation(tiny_simulation(tmp_path))
    c = apply(cfg, "pantograph.masses.head.mass", "9 kg", "s.yaml", "k")
    assert c.pantographs[0].model.masses[0].mass == 9.0 and cfg.pantographs[0].model.masses[0].mass == 6.0
    c = apply(c, "pantograph.head_suspension.working_zone", "2 cm", "s.yaml", "k")
    assert c.pantographs[0].model.head_suspension.working_zone == pytest.approx(0.02)
    assert apply(cfg, "speed", "250 km/h", "s.yaml", "k").speed == pytest.approx(250 / 3.6)
    assert apply(cfg, "solver.time_step", "0.5 ms", "s.yaml", "k").solver.time_step == pytest.approx(5e-4)
    mech = apply(cfg, "pantograph", str(MODELS / "pantographs" / "benchmark-3mass-two-strips-mechanical.yaml"),
                 "s.yaml", "k")
    assert mech.pantographs[0].model.head_suspension.type == "mechanical"


@pytest.mark.parametrize("path, value, expected", [
    ("pantograph.head_suspension.stifness", "1 N/m", "unknown field 'stifness' under 'pantograph.head_suspension'; "
                                                     "allowed fields: piston_area, rod_area"),
    ("pantograph.masses.bow.mass", "1 kg", "no item 'bow' under 'pantograph.masses'; items: head, frame, base"),
    ("sped", "1 km/h", "unknown field 'sped' at the top level; allowed: pantograph, catenary"),
    ("pantograph.head_suspension.stiffness", 350, "needs a unit, e.g. '350 N/m'"),
    ("pantograph.masses.head.mass", "2 m", "wrong unit: expected something convertible to kg"),
    ("pantograph.head_suspension.working_zone", "10 cm", "half the working zone (0.05 m) must be inside the stroke"),
])
def test_bad_paths_and_values_are_config_errors_naming_file_and_key(tmp_path, path, value, expected):
    cfg = load_simulation(tiny_simulation(tmp_path))
    with pytest.raises(ConfigError) as exc:
        apply(cfg, path, value, "study.yaml", f"cases[0].parameters.{path}")
    assert "study.yaml" in str(exc.value) and f"cases[0].parameters.{path}" in str(exc.value)
    assert expected in str(exc.value)


def test_grid_runs_every_combination_and_writes_sweep_json(tmp_path):
    sim = tiny_simulation(tmp_path)
    (tmp_path / "grid.yaml").write_text(yaml.safe_dump({
        "name": "grid", "simulation": str(sim),
        "grid": [{"path": "pantograph.masses.head.mass", "values": ["6 kg", "12 kg"]},
                 {"path": "pantograph.head_suspension.stiffness", "values": ["350 N/m", "3500 N/m"]}]}))
    study = load_sweep(tmp_path / "grid.yaml")
    assert [c.name for c in study.cases_] == ["mass=6kg-stiffness=350N_per_m", "mass=6kg-stiffness=3500N_per_m",
                                              "mass=12kg-stiffness=350N_per_m", "mass=12kg-stiffness=3500N_per_m"]
    result = run_sweep(study, tmp_path / "out")
    written = json.loads((tmp_path / "out" / "sweep.json").read_text())
    assert [c["parameters"] for c in written["cases"]][3] == {"pantograph.masses.head.mass": "12 kg",
                                                              "pantograph.head_suspension.stiffness": "3500 N/m"}
    sig = {c["name"]: c["pantographs"][0]["stats"]["std_N"] for c in result["cases"]}
    print("\n", sig)
    assert len(set(round(v, 6) for v in sig.values())) == 4  # every parameter reaches the physics


@pytest.mark.extended
def test_the_head_suspension_case_study_runs_on_a_short_stretch(tmp_path):
    study = load_sweep(STUDIES / "head-suspension-cases.yaml")
    assert [c.name.split("-")[0] for c in study.cases_] == ["1", "2", "3", "4", "5", "6"]
    m = [c.config.pantographs[0].model for c in study.cases_]
    assert m[0].head_suspension.type == "mechanical" and m[1].head_suspension.stiffness == 3500.0
    assert m[2].head_suspension.stiffness == pytest.approx(350.0) and m[3].head_suspension.working_zone == 0.02
    assert m[4].masses[0].mass == pytest.approx(1.25 * m[2].masses[0].mass)
    assert m[5].masses[0].mass == pytest.approx(1.5 * m[2].masses[0].mass)
    short = replace(study, cases_=tuple(replace(c, config=c.config.with_changes(
        distance=15.0, analysis=replace(c.config.analysis, section=(12.0, 24.0)))) for c in study.cases_[1:3]))
    result = run_sweep(short, tmp_path / "out")
    for c in result["cases"]:
        assert c["pantographs"][0]["stats"]["mean_N"] > 100 and c["pantographs"][0]["stats"]["contact_loss_pct"] < 50
