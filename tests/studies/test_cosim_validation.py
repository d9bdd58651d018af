"""The co-simulation's three-step validation (``pantocat validate cosim``): its pieces. The end-to-end
figures on the long line are measured by the command itself (docs/cosimulation.md); the bad input
is in the corpus (tests/data/bad/simulation-cosim-validation-*.yaml)."""
from dataclasses import replace

import numpy as np
import pytest
import yaml

from pantocat.config.catenary import load_catenary
from pantocat.config.pantograph import load_pantograph
from pantocat.errors import ConfigError
from pantocat.studies import cosim_validation as cv
from pantocat.studies.frf import FRFResult, frf_lumped
from pantocat.studies.identify_points import chain_point_stiffness, identify_from_points
from tests.conftest import MODELS, STUDIES

LONG_LINE = MODELS / "catenaries" / "highspeed-25kv-60m.yaml"
RIGID = MODELS / "pantographs" / "generic-highspeed-multibody.yaml"


def test_the_long_line_takes_a_400_m_section_after_two_entry_spans_and_the_en_line_does_not():
    line = load_catenary(LONG_LINE)
    assert len(line.span_lengths) == 20 and line.length == pytest.approx(1200.0)
    assert cv._section(line, 400.0) == pytest.approx((120.0, 520.0))
    with pytest.raises(ConfigError, match=r"en50318-2002.yaml: spans: .* 640 m needed"):
        cv._section(load_catenary(MODELS / "catenaries" / "en50318-2002.yaml"), 400.0)


def test_the_validation_runs_the_section_from_the_line_at_300_kmh_in_co_simulation():
    cfg = cv._simulation(str(RIGID), str(LONG_LINE), 300.0, 2, (120.0, 520.0), str(RIGID))
    assert cfg.solver.mode == "cosim" and cfg.speed == pytest.approx(300 / 3.6)
    assert cfg.section() == (120.0, 520.0) and cfg.travel() == pytest.approx(520.0)
    assert cfg.pantographs[0].start + cfg.travel() < cfg.catenary.length - 2 * 60.0


def test_a_point_the_pantograph_file_does_not_name_is_refused_with_its_key():
    with pytest.raises(ConfigError, match=r"benchmark-3mass.yaml: joints: the FRF point 'knee'"):
        cv._check_points(load_pantograph(MODELS / "pantographs" / "benchmark-3mass.yaml"), ("strips", "knee"))
    cv._check_points(load_pantograph(RIGID), cv.FRF_POINTS)   # the multibody file has all three


def test_the_driving_point_stiffness_at_the_head_is_the_chains_frf():
    model = load_pantograph(MODELS / "pantographs" / "benchmark-3mass.yaml")
    f = np.geomspace(0.5, 20.0, 12)
    np.testing.assert_allclose(chain_point_stiffness(model, f, 0), frf_lumped(model, f).dynamic_stiffness, rtol=1e-12)
    # at the base (on the roof spring), quasi-statically: its own spring, the others riding along
    k0 = chain_point_stiffness(model, np.array([1e-4]), 2)[0]
    assert k0.real == pytest.approx(model.masses[2].stiffness, rel=1e-3)


@pytest.mark.extended
def test_the_three_point_fit_recovers_a_known_chain_and_its_ratios():
    """FRFs of a known chain at its three masses, the frame and base points seen through ratios
    0.7 and 0.3: the fit, the base spring following from the chain's static stiffness as in the
    validation, must find them and reproduce all three curves."""
    model = load_pantograph(MODELS / "pantographs" / "benchmark-3mass.yaml")
    model = replace(model, masses=tuple(replace(m, damping=d) for m, d in zip(model.masses, (30.0, 60.0, 100.0))))
    f = np.geomspace(0.5, 20.0, 24)
    ratios = {"upper_arm": 0.7, "knee": 0.3}
    frfs = {p: FRFResult(p, "", f, chain_point_stiffness(model, f, i) / ratios.get(p, 1.0) ** 2)
            for p, i in (("strips", 0), ("upper_arm", 1), ("knee", 2))}
    static = 1.0 / sum(1.0 / m.stiffness for m in model.masses)
    ident = identify_from_points(frfs, model, static_stiffness=static)
    assert all(e["max_percent"] < 2.0 for e in ident.errors.values()), ident.errors
    assert ident.model.masses[2].stiffness == pytest.approx(model.masses[2].stiffness, rel=0.05)
    assert ident.ratios["upper_arm"] == pytest.approx(0.7, rel=0.05)
    assert ident.ratios["knee"] == pytest.approx(0.3, rel=0.05)


@pytest.mark.extended
def test_the_point_drive_gives_the_same_stiffness_whatever_its_spring():
    """K = k (U - Y) / Y does not depend on the drive spring k (a linear system): 2e6 and 2e7 N/m
    agree at the knee and the upper arm (measured: within 0.07 %)."""
    from pantocat.studies.frf_points import frf_at

    model = load_pantograph(RIGID)
    f = np.array([4.0, 12.0])
    for point in ("knee", "upper_arm"):
        soft, stiff = (frf_at(model, point, f, drive_stiffness=k).dynamic_stiffness for k in (2e6, 2e7))
        np.testing.assert_allclose(soft, stiff, rtol=3e-3)
        assert np.all(np.abs(stiff) > 1e4)   # a heavy frame point: tens of kg of apparent mass at 12 Hz


def test_the_two_pantograph_pair_on_the_long_line_differs_only_in_solver_mode():
    a = yaml.safe_load((STUDIES / "highspeed-two-pantographs.yaml").read_text())
    b = yaml.safe_load((STUDIES / "highspeed-two-pantographs-cosim.yaml").read_text())
    assert a["solver"].pop("mode") == "monolithic" and b["solver"].pop("mode") == "cosim"
    a.pop("name"), b.pop("name")
    assert a == b


def test_the_fits_own_chain_evaluation_is_the_chains():
    """The fit's written-out 3x3 chain (its cost is evaluated tens of thousands of times) against
    the model's own driving-point stiffness at all three masses."""
    from pantocat.studies.identify_points import _model_k

    model = load_pantograph(MODELS / "pantographs" / "benchmark-3mass.yaml")
    model = replace(model, masses=tuple(replace(m, damping=d) for m, d in zip(model.masses, (30.0, 60.0, 100.0))))
    f = np.geomspace(0.5, 20.0, 12)
    x = np.log10([*(m.mass for m in model.masses), *(m.stiffness for m in model.masses),
                  *(m.damping for m in model.masses), 0.7, 0.3])
    points = ["strips", "upper_arm", "knee"]
    k = _model_k(x, points, {p: FRFResult(p, "", f, f) for p in points})
    for p, i, r in (("strips", 0, 1.0), ("upper_arm", 1, 0.7), ("knee", 2, 0.3)):
        np.testing.assert_allclose(k[p], chain_point_stiffness(model, f, i) / r ** 2, rtol=1e-10)


def test_validate_cosim_without_its_files_says_what_it_needs(capsys):
    from pantocat import cli

    assert cli.main(["validate", "cosim"]) == 2
    assert "needs a pantograph file" in capsys.readouterr().err
    assert cli.main(["validate", "cosim", str(RIGID)]) == 2
    err = capsys.readouterr().err
    assert "generic-highspeed-multibody.yaml: a pantograph file needs the line: --line LINE.yaml" in err


@pytest.mark.extended   # 2-12 s on the shared machine (the Nelder-Mead polish)
def test_a_progress_callback_that_returns_true_does_not_cut_the_fit_short():
    """A progress bar's update() returns True when it redraws; scipy's evolution stops on a true
    callback value. The fit must run its generations whatever the callback returns."""
    model = load_pantograph(MODELS / "pantographs" / "benchmark-3mass.yaml")
    f = np.geomspace(0.5, 20.0, 6)
    frfs = {"strips": FRFResult("strips", "", f, chain_point_stiffness(model, f, 0))}
    calls = []
    identify_from_points(frfs, model, maxiter=4, progress=lambda g: calls.append(g) or True)
    assert calls[:4] == [1, 2, 3, 4]


def test_a_base_spring_from_the_static_stiffness_gives_the_chain_that_stiffness_at_the_head():
    """Springs in series: the base spring that follows from a quasi-static stiffness K gives the
    chain K at its head at 0 Hz; a flat or rising characteristic (K <= 0) gives the floor spring."""
    from pantocat.studies.identify import chain_of
    from pantocat.studies.identify_points import BASE_SPRING, BASE_SPRING_CEILING, BASE_SPRING_FLOOR, _with_base

    model = load_pantograph(MODELS / "pantographs" / "benchmark-3mass.yaml")
    free = np.log10([5.0, 8.0, 6.0, 7000.0, 2e4, 50.0, 40.0, 20.0])   # masses, head and frame springs, dampings
    for static in (25.0, 300.0):
        x = _with_base(free, static)
        chain = chain_of(x, 100.0, 0.0, 0.0, tuple(model.strips))
        assert chain_point_stiffness(chain, np.array([0.0]), 0)[0].real == pytest.approx(static, rel=1e-9)
        k = [7000.0, 2e4, 10.0 ** x[BASE_SPRING]]
        assert 1.0 / sum(1.0 / np.array(k)) == pytest.approx(static, rel=1e-9)
    for static in (-0.5, 0.0):
        assert 10.0 ** _with_base(free, static)[BASE_SPRING] == BASE_SPRING_FLOOR
    # stiffer than the head and frame springs in series (5 185 N/m) can give: the stiffest base spring
    assert 10.0 ** _with_base(free, 6000.0)[BASE_SPRING] == pytest.approx(BASE_SPRING_CEILING)


def test_a_lumped_sources_static_stiffness_is_its_springs_in_series():
    from pantocat.studies import cosim_validation as cv

    model = load_pantograph(MODELS / "pantographs" / "benchmark-3mass.yaml")
    v = cv.CosimValidation(model, None, ("strips",), cv.FREQUENCIES)
    assert cv.source_static_stiffness(v) == pytest.approx(1.0 / sum(1.0 / m.stiffness for m in model.masses), rel=1e-9)
