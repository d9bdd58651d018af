"""Holding a pantograph's mean contact force (``mean_force:`` on a placement, studies/trim.py), and
the force balance it rests on: the mean contact force is the static force plus the aerodynamic
uplift, plus the mean torque of an asymmetric base damper on the multibody pantograph."""
from dataclasses import replace

import pytest

from pantocat.config.simulation import load_simulation
from pantocat.errors import ConfigError, SolverError
from pantocat.pantograph import mean_contact_force
from pantocat.post.summary import summarize
from pantocat.studies import trim
from pantocat.studies.parameters import apply_all
from pantocat.studies.run import run_or_resume, simulate
from pantocat.studies.sweep import load_sweep, run_sweep
from tests.conftest import STUDIES, write_yaml


def _short_fast(spans=4, **placement):
    cfg = load_simulation(STUDIES / "en50318-300kmh-fast.yaml")
    cat = cfg.catenary
    cat = replace(cat, span_lengths=cat.span_lengths[:spans], dropper_positions=cat.dropper_positions[:spans],
                  presag_at_droppers=cat.presag_at_droppers[:spans])
    p = replace(cfg.pantographs[0], **placement)
    return replace(cfg, catenary=cat, pantographs=(p,), analysis=replace(cfg.analysis, section=None))


def test_the_secant_trim_converges_on_a_nonlinear_response_and_keeps_its_history():
    calls = []

    def means_of(uplifts):  # a stiffening, offset response with a wrong first slope guess
        calls.append(uplifts["p"])
        s = uplifts["p"]
        return {"p": 90.0 + 0.8 * s + 0.002 * s * s}

    hist = trim.trim_static_uplift({"p": 157.0}, {"p": 70.0}, means_of, lambda n, s: 1.0)["p"]
    assert abs(hist[-1][1] - 157.0) <= trim.TOLERANCE * 157.0
    assert len(hist) == len(calls) <= trim.MAX_RUNS and hist[0] == (70.0, 90.0 + 56.0 + 9.8)


def test_a_mean_force_that_falls_with_the_uplift_is_refused_with_the_runs():
    with pytest.raises(SolverError, match="does not rise"):
        trim.trim_static_uplift({"p": 150.0}, {"p": 70.0}, lambda u: {"p": 200.0 - u["p"]}, lambda n, s: -1.0)


def test_a_lumped_pantograph_is_held_at_its_mean_force_on_the_fast_line(tmp_path):
    """The lumped chain's mean is its static + aerodynamic force, so the force balance's slope (1) is
    the response: the first correction lands within tolerance."""
    target = 160.0
    cfg = _short_fast(mean_force=target)
    model = cfg.pantographs[0].model
    summary, resumed = run_or_resume(cfg, tmp_path / "held")
    hold = summary["pantographs"][0]["mean_force_hold"]
    print("\n", hold, mean_contact_force(model, cfg.speed))
    assert not resumed and hold["within_tolerance"] and len(hold["runs"]) <= 2
    assert abs(summary["pantographs"][0]["stats"]["mean_N"] - target) <= 0.01 * target
    # the uplift moved by the force gap, as the force balance says
    gap = target - hold["runs"][0]["mean_N"]
    assert hold["static_uplift_N"] - model.static_uplift == pytest.approx(gap, rel=0.05, abs=0.05)
    # the study resumes on the configuration as asked (with its target), not the trimmed one
    assert run_or_resume(cfg, tmp_path / "held")[1] is True


def test_mean_force_in_a_simulation_file_is_read_with_its_unit(tmp_path):
    text = (STUDIES / "en50318-300kmh-fast.yaml").read_text().replace(
        "start: 10 m}", "start: 10 m, mean_force: 157 N}").replace("../models", str(STUDIES.parent / "models"))
    cfg = load_simulation(write_yaml(tmp_path / "held.yaml", text))
    assert cfg.pantographs[0].mean_force == 157.0
    with pytest.raises(ConfigError, match="mean_force"):
        load_simulation(write_yaml(tmp_path / "bad.yaml", text.replace("157 N", "-3 N")))


@pytest.mark.extended
@pytest.mark.parametrize("raising, lowering, offset", [(1200.0, 1200.0, False), (800.0, 1600.0, True)])
def test_multibody_mean_force_is_static_plus_aero_unless_the_base_damper_is_asymmetric(raising, lowering, offset):
    """55 m line, 300 km/h: with a symmetric base damper the mean is the force balance's static +
    aerodynamic force; the model's damper (harder when lowering) lifts the mean by its mean torque."""
    cfg = load_simulation(STUDIES / "head-suspension-multibody-300kmh.yaml")
    cfg = replace(cfg, pantographs=(replace(cfg.pantographs[0], mean_force=None),))
    cfg = apply_all(cfg, {"pantograph.actuation.damper_raising": f"{raising} N*m*s/rad",
                          "pantograph.actuation.damper_lowering": f"{lowering} N*m*s/rad"}, "test", "parameters")
    p = summarize(simulate(cfg))["pantographs"][0]
    rel = p["stats"]["mean_N"] / p["expected_mean_N"] - 1.0
    print(f"\ndamper {raising}/{lowering}: mean {p['stats']['mean_N']:.2f} N, force balance "
          f"{p['expected_mean_N']:.2f} N ({rel:+.2%})")
    if offset:
        assert rel > 0.01
    else:
        assert abs(rel) < 0.005


@pytest.mark.extended
def test_multibody_head_suspension_cases_hold_157_newtons(tmp_path):
    """The multibody head-suspension study: both heads at 157 N mean within 1 % over its analysis
    section (220-330 m). The pantograph starts one span before the section instead of at 10 m: the
    hold acts on that section's mean, and the run costs half."""
    sweep = load_sweep(STUDIES / "head-suspension-multibody-cases.yaml")
    later = lambda cfg: replace(cfg, pantographs=(replace(cfg.pantographs[0], start=cfg.section()[0] - 60.0),))  # noqa: E731
    sweep = replace(sweep, cases_=tuple(replace(c, config=later(c.config)) for c in sweep.cases_))
    result = run_sweep(sweep, tmp_path / "out")
    for c in result["cases"]:
        p = c["pantographs"][0]
        print("\n", c["name"], p["stats"], p["mean_force_hold"])
        assert abs(p["stats"]["mean_N"] - 157.0) <= 0.01 * 157.0
