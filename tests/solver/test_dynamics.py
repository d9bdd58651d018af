"""Dynamic runs: force balance, time-step convergence, quasi-static consistency, several pantographs."""
from dataclasses import replace

import numpy as np
import pytest

from pantocat.catenary.statics import find_static_equilibrium
from pantocat.config.catenary import load_catenary
from pantocat.config.pantograph import LumpedMass, LumpedPantograph, StripModel
from pantocat.config.simulation import PantographPlacement, SimulationConfig, load_simulation
from pantocat.post.summary import summarize
from pantocat.solver.registry import simulate
from tests.conftest import MODELS, STUDIES
from pantocat.pantograph import mean_contact_force


def no_files(cfg: SimulationConfig) -> SimulationConfig:
    return replace(cfg, output=replace(cfg.output, solution_file=False))


def test_slow_constant_force_lifts_the_wire_by_its_static_elasticity():
    """At walking pace the dynamic uplift under a constant-force pantograph is the static one."""
    cat = load_catenary(MODELS / "catenaries" / "tram-trolley-30m.yaml")
    soft = LumpedPantograph("constant force", "test", (LumpedMass("head", 5.0, 20.0, 60.0),), 100.0, 0.0, 0.0,
                            (StripModel("head", 0.0),))
    x_mid = cat.support_x[3] + 15.0
    cfg = SimulationConfig("quasi-static", "test", cat, (PantographPlacement("p", soft, x_mid - 3.0),),
                           speed=2.0, distance=3.0)
    r = simulate(no_files(cfg))
    static = find_static_equilibrium(cat)
    uplift_static = static.uplift_under_force(x_mid, 100.0)
    uplift_dynamic = r.strips[0].height[-1] - static.wire_dy("contact_wire")[np.argmin(np.abs(static.geometry.node_x - x_mid))]
    # the strip sits F/k_c above the wire surface: compare wire heights
    uplift_dynamic -= 100.0 / cfg.contact.stiffness
    assert r.strips[0].force[-1] == pytest.approx(100.0, rel=0.02)
    assert uplift_dynamic == pytest.approx(uplift_static, rel=0.02)


@pytest.fixture(scope="module")
def en50318_300():
    cfg = no_files(load_simulation(STUDIES / "en50318-300kmh.yaml"))
    return cfg, summarize(simulate(cfg))


# two whole EN runs, one at half the step: a convergence study, the extended tier (the EN
# validation at the default step stays in the default tier, tests/studies/test_validation_en50318.py)
@pytest.mark.extended
def test_halving_the_time_step_changes_sigma_by_less_than_2_percent(en50318_300):
    cfg, coarse = en50318_300
    fine_cfg = replace(cfg, solver=replace(cfg.solver, time_step=cfg.solver.time_step / 2))
    fine = summarize(simulate(fine_cfg))
    s0, s1 = coarse["pantographs"][0]["stats"], fine["pantographs"][0]["stats"]
    print(f"sigma {s0['std_N']:.3f} N at {cfg.solver.time_step * 1e3:g} ms, {s1['std_N']:.3f} N at half the step")
    assert s1["std_N"] == pytest.approx(s0["std_N"], rel=0.02)
    assert s1["mean_N"] == pytest.approx(s0["mean_N"], rel=0.01)


# the same whole run as tests/solver/test_cosim.py's monolithic reference, which the default tier
# makes (two pantographs on the 55 m line): here the extended tier
@pytest.mark.extended
def test_two_pantographs_200m_apart_on_the_55m_line():
    """Shipped study: both run, plausible statistics, and the trailing pantograph, riding on the
    waves the leading one leaves, sees the larger standard deviation."""
    cfg = no_files(load_simulation(STUDIES / "benchmark55-two-pantographs.yaml"))
    s = summarize(simulate(cfg))
    lead, trail = (next(p for p in s["pantographs"] if p["name"] == n)["stats"] for n in ("leading", "trailing"))
    expected = mean_contact_force(cfg.pantographs[0].model, cfg.speed)
    for st in (lead, trail):
        assert st["mean_N"] == pytest.approx(expected, rel=0.02)   # force balance, each pantograph
        assert 0.05 * expected < st["std_N"] < 0.6 * expected      # neither rigid nor chaotic
    assert trail["std_N"] > lead["std_N"]
    print(f"leading sigma {lead['std_N']:.1f} N, trailing {trail['std_N']:.1f} N")


def test_solution_file_matches_the_rebuilt_system_for_the_viewer(tmp_path):
    from pantocat.studies.run import run_to_folder
    from pantocat.studies.view import load_for_viewer

    cfg = load_simulation(STUDIES / "en50318-300kmh.yaml")
    cfg = cfg.with_changes(distance=3.0, analysis=replace(cfg.analysis, section=(10.0, 13.0)))
    run_to_folder(cfg, tmp_path)
    _, mbs, solution = load_for_viewer(cfg, tmp_path / "solution.sol")
    assert solution["data"].shape[0] >= 3  # frames every 10 ms
    assert solution["data"].shape[1] >= mbs.systemData.ODE2Size() + 1
    for f in ("summary.json", "timeseries.csv", "contact_force.png", "uplift.png", "resolved_config.json"):
        assert (tmp_path / f).exists()
    assert not list(tmp_path.glob("*.part"))  # nothing half-written left behind
