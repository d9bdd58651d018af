"""Head suspensions tested like physics: the polytropic closed form, the four slopes of the
pneumatic head curve, hysteresis where friction and the valve dissipate, force balance on a run."""
from dataclasses import replace

import numpy as np
import pytest
import yaml

from pantocat.config.pantograph import load_pantograph
from pantocat.config.simulation import load_simulation
from pantocat.errors import ConfigError
from pantocat.pantograph.head_suspension import ATMOSPHERE, pneumatic_force, static_stroke, volumes
from pantocat.studies.head_curve import analyse, closed_form_check, head_curve, run_rig
from pantocat.studies.run import simulate
from tests.conftest import MODELS
from pantocat.pantograph import mean_contact_force

PNEUMATIC = MODELS / "pantographs" / "benchmark-3mass-two-strips-pneumatic.yaml"
MECHANICAL = MODELS / "pantographs" / "benchmark-3mass-two-strips-mechanical.yaml"


@pytest.fixture(scope="module")
def models():
    p = load_pantograph(PNEUMATIC)
    case4 = replace(p, head_suspension=replace(p.head_suspension, stiffness=350.0, working_zone=0.02))
    return load_pantograph(MECHANICAL), case4


def test_sealed_chambers_follow_the_polytropic_law_within_1_percent(models):
    h = models[1].head_suspension
    check = closed_form_check(h, h.supply_force, 0.03)
    print("\nmax error cap / rod chamber force [%]:", check["max_error_cap_pct"], check["max_error_rod_pct"])
    assert check["max_error_cap_pct"] < 1.0 and check["max_error_rod_pct"] < 1.0
    # and the closed form is not trivially flat: 30 mm of stroke changes the cap force by > 5 %
    v0, v = volumes(h, 0.0)[0], volumes(h, 0.03)[0]
    p0 = h.supply_pressure + ATMOSPHERE
    assert abs((p0 * (v0 / v) ** h.polytropic_index - p0) / (p0 - ATMOSPHERE)) > 0.05


def test_pneumatic_head_curve_has_four_slopes_and_a_near_zero_working_zone(models):
    mech, pneu = models
    _, rm = head_curve(mech)
    _, rp = head_curve(pneu)
    k0 = rm["stiffness_N_per_m"]["working_zone"]
    k = rp["stiffness_N_per_m"]
    print("\nmechanical", rm["stiffness_N_per_m"], "\npneumatic", k)
    assert k0 == pytest.approx(mech.head_suspension.stiffness, rel=0.01)
    assert abs(k["working_zone"]) <= 0.1 * k0
    assert k["lower_spring"] == pytest.approx(350.0, rel=0.05)
    assert k["upper_spring"] == pytest.approx(350.0, rel=0.05)
    assert k["upper_stop"] == pytest.approx(350.0 + 1e5, rel=0.02)
    assert rp["polytropic_check"]["max_error_cap_pct"] < 1.0


def test_hysteresis_comes_from_friction_and_the_valve_and_vanishes_without_them(models):
    h = models[1].head_suspension
    lossy = analyse(h, run_rig(h, h.supply_force, 0.03))["hysteresis_J"]
    friction_only = replace(h, orifice=h.orifice * 1e3, damping=0.0)
    rubbing = analyse(friction_only, run_rig(friction_only, h.supply_force, 0.03))["hysteresis_J"]
    ideal = replace(h, orifice=h.orifice * 1e3, damping=0.0, friction_force=0.0)
    lossless = analyse(ideal, run_rig(ideal, h.supply_force, 0.03))["hysteresis_J"]
    print(f"\nloop area: valve+friction {lossy:.4f} J, friction only {rubbing:.4f} J, neither {lossless:.5f} J")
    # Coulomb friction alone: a loop 2 F_c high and 2 x 30 mm wide
    assert rubbing == pytest.approx(2 * h.friction_force * 2 * 0.03, rel=0.1)
    assert lossy > rubbing > 20 * lossless


def test_static_stroke_puts_the_piston_on_a_spring_when_the_supply_does_not_balance(models):
    h = models[1].head_suspension
    assert static_stroke(h, h.supply_force) == 0.0
    u = static_stroke(h, h.supply_force + 3.5)   # 3.5 N more: the lower spring compresses by 10 mm
    assert u == pytest.approx(-0.01 - 0.5 * h.working_zone, rel=1e-6)
    assert pneumatic_force(h, u, 0.0, *(2 * [h.supply_pressure + ATMOSPHERE])) == pytest.approx(h.supply_force + 3.5)


@pytest.mark.extended
def test_force_balance_mean_contact_force_on_a_short_run(tmp_path):
    """Quasi-static (20 km/h, two whole spans): the strips push the wire with the static uplift plus
    the aerodynamic force, less what the roof spring (the chain's lowest link) gives back as the
    head follows the wire's sag: F = F_up + F_aero - k_roof (y - y_0)."""
    sim = {"name": "balance", "catenary": str(MODELS / "catenaries" / "tram-trolley-30m.yaml"),
           "pantographs": [{"name": "p", "model": str(PNEUMATIC), "start": "30 m"}], "speed": "20 km/h",
           "distance": "60 m", "analysis": {"section": ["30 m", "90 m"]}, "outputs": {"solution_file": False},
           "solver": {"time_step": "2 ms"}}
    (tmp_path / "sim.yaml").write_text(yaml.safe_dump(sim))
    cfg = load_simulation(tmp_path / "sim.yaml")
    model = cfg.pantographs[0].model
    r = simulate(cfg)
    force = r.total_force("p")
    y = np.mean([s.height for s in r.strips_of("p")], axis=0)
    expected = mean_contact_force(model, cfg.speed) - model.masses[-1].stiffness * (np.mean(y) - y[0])
    print(f"\nmean {np.mean(force):.3f} N, expected {expected:.3f} N (uncorrected {mean_contact_force(model, cfg.speed):.2f}),"
          f" head {1e3 * (np.mean(y) - y[0]):.1f} mm below its start on average")
    assert np.mean(force) == pytest.approx(expected, rel=0.01)
    assert abs(np.mean(y) - y[0]) > 0.01  # the correction matters: the wire sags by centimetres


def test_multibody_pantograph_runs_on_pneumatic_heads_in_static_balance(tmp_path):
    from pantocat.pantograph.multibody import plan_layout, solve_static_state

    model = load_pantograph(MODELS / "pantographs" / "generic-highspeed-multibody-pneumatic.yaml")
    layout = plan_layout(model, x0=0.0, speed=300 / 3.6, head_height=5.3, rail_level=0.0)
    static = solve_static_state(layout)
    mech = load_pantograph(MODELS / "pantographs" / "generic-highspeed-multibody.yaml")
    static_m = solve_static_state(plan_layout(mech, x0=0.0, speed=300 / 3.6, head_height=5.3, rail_level=0.0))
    assert sum(static.strip_forces) == pytest.approx(sum(static_m.strip_forces), rel=1e-3)


def test_bad_head_suspension_names_file_and_key(tmp_path):
    data = yaml.safe_load(PNEUMATIC.read_text())
    data["head_suspension"]["rod_area"] = {"value": "20 cm**2", "provenance": "assumed"}
    data["head_suspension"]["stroke"] = "40 mm"
    f = tmp_path / "bad.yaml"
    f.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError) as exc:
        load_pantograph(f)
    text = str(exc.value)
    assert "bad.yaml: head_suspension.rod_area: must be smaller than piston_area" in text
    assert "head_suspension.stroke: a physical parameter needs a value and its provenance" in text
