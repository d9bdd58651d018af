"""The multibody pantograph on the EN 50318 line (shipped study), and its identified 3-mass
equivalent on the same line: the equivalent must reproduce the multibody sigma within 5 %."""
from dataclasses import replace

import pytest

from pantocat.config.pantograph import load_pantograph
from pantocat.config.registry import resolve
from pantocat.config.simulation import PantographPlacement, load_simulation
from pantocat.post.summary import summarize
from pantocat.solver.registry import simulate
from tests.conftest import MODELS


@pytest.fixture(scope="module")
def multibody_run():
    cfg = load_simulation(resolve("en50318-300kmh-multibody", "study"))
    cfg = replace(cfg, output=replace(cfg.output, solution_file=False))
    res = simulate(cfg)
    return cfg, res, summarize(res)


@pytest.mark.extended
def test_multibody_study_runs_with_force_balance_and_pressure_at_set_point(multibody_run):
    cfg, res, summary = multibody_run
    s = summary["pantographs"][0]
    assert s["stats"]["contact_loss_pct"] == 0.0
    assert s["stats"]["mean_N"] == pytest.approx(s["expected_mean_N"], rel=0.05)
    assert len(s["strips"]) == 2  # statistics per strip and for the pantograph
    p = res.signals["multibody"]["pressure"]
    assert abs(p.mean() - cfg.pantographs[0].model.control.setpoint(cfg.speed)) < 0.01 * p.mean()


# an FRF, an identification and a third whole run: the extended tier (identification stays in the
# default tier, tests/studies/test_identify.py)
@pytest.mark.extended
def test_identified_three_mass_model_reproduces_the_multibody_sigma(multibody_run, tmp_path):
    from pantocat.studies.impedance import frf_command

    cfg, _, summary = multibody_run
    frf_command(str(MODELS / "pantographs" / "generic-highspeed-multibody.yaml"), str(tmp_path), identify=True)
    lumped = load_pantograph(tmp_path / "equivalent-3mass.yaml")
    eq = replace(cfg, pantographs=(PantographPlacement("equivalent", lumped, cfg.pantographs[0].start),))
    sigma_eq = summarize(simulate(eq))["pantographs"][0]["stats"]["std_N"]
    sigma_mb = summary["pantographs"][0]["stats"]["std_N"]
    print(f"sigma multibody {sigma_mb:.2f} N, identified 3-mass {sigma_eq:.2f} N")
    assert sigma_eq == pytest.approx(sigma_mb, rel=0.05)
