"""The shipped head-suspension simulations and the multibody comparison, on short stretches."""
from dataclasses import replace
from pathlib import Path

import pytest

from pantocat.config.simulation import load_simulation
from pantocat.post.summary import summarize
from pantocat.studies.run import simulate
from pantocat.studies.sweep import load_sweep, run_sweep
from tests.conftest import STUDIES
from pantocat.pantograph import mean_contact_force


def short(cfg, distance=12.0, section=(12.0, 20.0)):
    return cfg.with_changes(distance=distance, analysis=replace(cfg.analysis, section=section))


@pytest.mark.parametrize("name, head", [("head-suspension-300kmh", "mechanical"),
                                        ("head-suspension-pneumatic-300kmh", "pneumatic")])
def test_head_suspension_base_simulations_run_on_a_short_stretch(name, head):
    cfg = load_simulation(STUDIES / f"{name}.yaml")
    model = cfg.pantographs[0].model
    assert model.head_suspension.type == head and len(model.strips) == 2
    assert mean_contact_force(model, cfg.speed) == pytest.approx(169.0, rel=1e-3)  # static + aerodynamic
    s = summarize(simulate(short(cfg)))
    assert 100 < s["pantographs"][0]["stats"]["mean_N"] < 240


def test_multibody_pantograph_on_mechanical_and_pneumatic_heads_short_stretch(tmp_path):
    study = load_sweep(STUDIES / "head-suspension-multibody-cases.yaml")
    assert Path(study.cases[0].file).stem == "head-suspension-multibody-300kmh"
    types = [c.config.pantographs[0].model.strip_bodies[0].suspension.type for c in study.cases_]
    assert types == ["mechanical", "pneumatic"]
    assert all(c.config.pantographs[0].mean_force == 157.0 for c in study.cases_)
    # short and without the mean-force hold (its runs are tested in test_mean_force_hold.py)
    unheld = [replace(c.config, pantographs=(replace(c.config.pantographs[0], mean_force=None),)) for c in study.cases_]
    quick = replace(study, cases_=tuple(replace(c, config=short(u, 15.0, (12.0, 24.0)))
                                        for c, u in zip(study.cases_, unheld)))
    result = run_sweep(quick, tmp_path / "out")
    mech, pneu = (c["pantographs"][0] for c in result["cases"])
    print("\nmechanical", mech["stats"], "\npneumatic", pneu["stats"], pneu["signal_ranges"]["front_head_stroke_m"])
    assert pneu["stats"]["mean_N"] == pytest.approx(mech["stats"]["mean_N"], rel=0.05)
    lo, hi = pneu["signal_ranges"]["front_head_stroke_m"]
    assert hi > lo and max(abs(lo), abs(hi)) < 0.03  # the piston moves, inside its stroke

