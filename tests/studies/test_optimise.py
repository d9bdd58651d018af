"""Optimisation of head-suspension parameters on a tiny problem: the budget is kept, every
evaluation is stored and reused on a rerun, the best design is written as a pantograph file."""
import json
from types import SimpleNamespace

import pytest
import yaml

import pantocat.studies.run as run_module
from pantocat.config.pantograph import load_pantograph
from pantocat.studies.optimise import best_pantograph_yaml, figures, load_optimisation, optimise
from tests.conftest import MODELS, STUDIES
from tests.conftest import tiny_simulation
from pantocat.pantograph import kind_of, mean_contact_force


def tiny_optimisation(tmp_path, budget=10, **extra):
    sim = tiny_simulation(tmp_path)
    data = {"name": "tiny", "simulation": str(sim),
            "variables": [{"path": "pantograph.head_suspension.stiffness", "bounds": ["200 N/m", "3500 N/m"]},
                          {"path": "pantograph.masses.head.mass", "bounds": ["5 kg", "9 kg"]}],
            "constraints": {"contact_loss": True, "hard_stop": True}, "budget": budget, "population": 5, **extra}
    (tmp_path / "opt.yaml").write_text(yaml.safe_dump(data))
    return load_optimisation(tmp_path / "opt.yaml")


def test_optimisation_keeps_its_budget_stores_every_evaluation_and_resumes(tmp_path, monkeypatch):
    opt = tiny_optimisation(tmp_path)
    out = tmp_path / "out"
    result = optimise(opt, out)
    ev = result["evaluations"]
    assert len(ev) == 10  # one population of 5 and one generation
    on_disk = json.loads((out / "optimisation.json").read_text())
    assert on_disk["evaluations"] == json.loads(json.dumps(ev))
    assert result["best"]["objective"] == min(e["objective"] for e in ev)
    for e in ev:  # the objective is sigma (no constraint violated on this gentle line)
        assert e["objective"] == pytest.approx(e["stats"]["std_N"]) and not any(e["violations"].values())
        assert (out / e["folder"] / "summary.json").exists()
        k = float(e["parameters"]["pantograph.head_suspension.stiffness"].split()[0])
        assert 200.0 <= k <= 3500.0
    assert len({e["folder"] for e in ev}) == 10
    calls = []
    real = run_module.simulate
    monkeypatch.setattr(run_module, "simulate", lambda cfg, *a, **k: calls.append(1) or real(cfg, *a, **k))
    again = optimise(opt, out)
    assert calls == [] and [e["resumed"] for e in again["evaluations"]] == [True] * 10
    assert again["best"] == result["best"]
    best = tmp_path / "best.yaml"
    best.write_text(best_pantograph_yaml(opt, result))
    model = load_pantograph(best)  # a valid pantograph file with the best values
    bk = float(result["best"]["parameters"]["pantograph.head_suspension.stiffness"].split()[0])
    assert model.head_suspension.stiffness == pytest.approx(bk, rel=1e-5)
    conv, scatter = figures(result)
    conv.savefig(tmp_path / "c.png")


SHIPPED_OPTIMISATIONS = ["head-suspension-optimise", "head-suspension-optimise-quick"]


@pytest.mark.parametrize("name", SHIPPED_OPTIMISATIONS)
def test_shipped_optimisations_load_and_evaluate_on_a_short_stretch(tmp_path, name):
    from dataclasses import replace

    opt = load_optimisation(STUDIES / f"{name}.yaml")
    assert [v.path.split(".")[-1] for v in opt.variables] == ["stiffness", "working_zone", "orifice", "mass"]
    assert opt.budget == (60 if name.endswith("optimise") else 12)
    base = opt.base.with_changes(distance=12.0, analysis=replace(opt.base.analysis, section=(12.0, 20.0)))
    short = replace(opt, base=base, budget=2, population=2)
    result = optimise(short, tmp_path / "out")
    assert len(result["evaluations"]) == 2 and result["best"]["stats"]["mean_N"] > 100


def test_shipped_optimised_design_loads_and_keeps_its_sigma_record():
    from tests.conftest import MODELS

    model = load_pantograph(MODELS / "pantographs" / "benchmark-3mass-two-strips-pneumatic-optimised.yaml")
    record = json.loads((STUDIES.parent / "docs" / "img" / "head-suspension-optimise-quick.json").read_text())
    best = record["best"]["parameters"]
    assert model.head_suspension.stiffness == pytest.approx(float(best["pantograph.head_suspension.stiffness"].split()[0]),
                                                           rel=1e-5)
    assert model.masses[0].mass == pytest.approx(float(best["pantograph.masses.head.mass"].split()[0]), rel=1e-5)
    assert mean_contact_force(model, 300 / 3.6) == pytest.approx(169.0, rel=1e-3)


@pytest.mark.parametrize("name", ["generic-highspeed-multibody-pneumatic.yaml", "benchmark-3mass-two-strips-pneumatic.yaml"])
def test_a_designed_head_suspension_is_written_back_where_the_kind_says_its_file_keeps_it(name, tmp_path):
    """The multibody record's strip bodies are its file's head.strips: the kind maps the path, and
    the file read back holds the designed stiffness and aerodynamic coefficient on every strip."""
    model = load_pantograph(MODELS / "pantographs" / name)
    seats = kind_of(model).head_suspensions(model)
    params = {f"pantograph.{seat.path}.stiffness": "1234 N/m" for seat in seats}
    params["pantograph.aero_v2"] = "0.0042 N*s**2/m**2"
    opt = SimpleNamespace(base=SimpleNamespace(pantographs=[SimpleNamespace(model=model)]), file="opt.yaml")
    (tmp_path / "best.yaml").write_text(best_pantograph_yaml(opt, {"optimisation": "t", "best": {"parameters": params}}))
    best = load_pantograph(tmp_path / "best.yaml")
    assert [s.suspension.stiffness for s in kind_of(best).head_suspensions(best)] == pytest.approx([1234.0] * len(seats))
    assert best.aero_v2 == pytest.approx(0.0042)
