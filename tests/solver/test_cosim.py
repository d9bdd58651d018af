"""Split-solver co-simulation (FE catenary + explicit MB pantographs) against the monolithic solver."""
from dataclasses import replace

import numpy as np
import pytest
import yaml

from pantocat.catenary.statics import find_static_equilibrium
from pantocat.config.simulation import load_simulation
from pantocat.errors import SolverError
from pantocat.post.compare import force_difference_rms, statistics_table
from pantocat.solver import cosim as cosim_solver
from pantocat.solver.coupling import InterfaceElement, extrapolate_motion
from pantocat.solver.registry import simulate
from pantocat.solver.scaffold import RunScaffold
from pantocat.studies.run import run_to_folder
from tests.conftest import STUDIES

MONO_FILE = STUDIES / "benchmark55-two-pantographs.yaml"
COSIM_FILE = STUDIES / "benchmark55-two-pantographs-cosim.yaml"
# acceptance of the co-simulation against the monolithic twin (relative, per pantograph)
TOLERANCE = {"mean_N": 0.01, "std_N": 0.03, "max_N": 0.08, "min_N": 0.08}


def no_files(cfg):
    return replace(cfg, output=replace(cfg.output, solution_file=False))


def with_solver(cfg, **kw):
    return replace(cfg, solver=replace(cfg.solver, **kw))


# -- cheap checks ---------------------------------------------------------------------------
def test_cosim_study_differs_from_the_monolithic_one_only_in_solver_mode():
    a = yaml.safe_load(MONO_FILE.read_text())
    b = yaml.safe_load(COSIM_FILE.read_text())
    assert a["solver"].pop("mode") == "monolithic"
    assert b["solver"].pop("mode") == "cosim"
    assert a == b


def test_hermite_interface_reproduces_a_cubic_and_linear_only_a_line():
    """The interface element's interpolation: Hermite is exact on cubics, linear on lines only."""
    def y(t):
        return 0.3 + 2.0 * t - 40.0 * t ** 2 + 5e3 * t ** 3

    def dy(t):
        return 2.0 - 80.0 * t + 15e3 * t ** 2

    t0, t1 = 0.010, 0.011
    ts = np.linspace(t0, t1, 7)
    errors = {}
    for kind in ("hermite", "linear"):
        ie = InterfaceElement(kind)
        ie.start(t0, y(t0), dy(t0), 0.1)
        ie.advance(t1, y(t1), dy(t1), 0.3)
        errors[kind] = max(abs(ie.height(t)[0] - y(t)) for t in ts)
        assert ie.height(t0)[0] == pytest.approx(y(t0)) and ie.height(t1)[0] == pytest.approx(y(t1))
        assert ie.height(0.5 * (t0 + t1))[1] == pytest.approx(0.2)  # material velocity: linear
    assert errors["hermite"] < 1e-12
    assert errors["linear"] > 1e-6


def test_strip_prediction_is_exact_for_a_cubic_motion():
    """The "strip" coupling's predictor extrapolates the strip's motion over the coming FE step."""
    def y(t):
        return 0.02 - 0.3 * t + 4.0 * t ** 2 - 900.0 * t ** 3

    def v(t):
        return -0.3 + 8.0 * t - 2700.0 * t ** 2

    history = [(0.010, y(0.010), v(0.010)), (0.011, y(0.011), v(0.011))]
    for t in (0.0115, 0.012):
        yp, vp = extrapolate_motion(history, t)
        assert yp == pytest.approx(y(t), abs=1e-13) and vp == pytest.approx(v(t), abs=1e-11)
    # a single state: constant velocity
    assert extrapolate_motion(history[:1], 0.012) == pytest.approx((y(0.010) + 0.002 * v(0.010), v(0.010)))


def test_unknown_coupling_is_refused_before_any_work():
    with pytest.raises(ValueError, match="coupling"):
        cfg = load_simulation(COSIM_FILE)
        cosim_solver.run(cfg, RunScaffold(cfg), coupling="jacobi")


# -- the two-pantograph benchmark: monolithic vs co-simulation ------------------------------
@pytest.fixture(scope="module")
def static55():
    cfg = load_simulation(MONO_FILE)
    return find_static_equilibrium(cfg.catenary, cfg.solver.element_length, n_probes=2)


def _measured_settings(cfg):
    """The Newton tolerance (1e-5) and full integration the two-pantograph figures were measured
    at: the comparison is of the coupling, and at the ANCF defaults (1e-4, reduced integration)
    Newton's own error moves the trailing minimum, 1.8 N at the edge of contact loss, by tenths of
    a newton in either run."""
    return replace(cfg, solver=replace(cfg.solver, newton_tolerance=1e-5, reduced_integration=False))


@pytest.fixture(scope="module")
def monolithic55(static55):
    return simulate(_measured_settings(no_files(load_simulation(MONO_FILE))), static=static55)


@pytest.fixture(scope="module")
def cosim55(static55):
    return simulate(_measured_settings(no_files(load_simulation(COSIM_FILE))), static=static55)


# two whole runs of the 55 m line (the slowest set-up of the suite after the EN validation): the
# extended tier; the co-simulation against the monolithic run on its first 60 m stays in the default
# tier (the short-case tests below)
@pytest.mark.validation  # two whole runs of the 55 m line with two pantographs (~4 min)
def test_cosim_matches_monolithic_on_two_pantographs(monolithic55, cosim55):
    cos = cosim55
    rows = statistics_table(cos, monolithic55)
    ratio = cos.wall_time["dynamics"] / monolithic55.wall_time["dynamics"]
    print(f"\ncost of the co-simulation: {cos.wall_time['dynamics']:.1f} s vs monolithic "
          f"{monolithic55.wall_time['dynamics']:.1f} s = {ratio:.2f}x; MB steps {cos.info['mb_steps']}")
    for r in rows:
        print(f"{r['pantograph']:9s} {r['quantity']:7s} mono {r['reference']:7.2f}  cosim {r['value']:7.2f}  "
              f"{100 * r['rel_diff']:+.2f} %")
    bad = [r for r in rows if abs(r["rel_diff"]) > TOLERANCE[r["quantity"]]]
    assert not bad, bad
    assert {r["pantograph"] for r in rows} == {"leading", "trailing"}


@pytest.mark.validation  # the same two whole runs
def test_cosim_trailing_minimum_within_8_percent(monolithic55, cosim55):
    """The hardest figure: the trailing pantograph's minimum sits at the edge of contact loss in the
    leading one's wake (1.76 N monolithic). With a force fixed over the FE step ("force" coupling)
    it came out 1.20 N (-32 %); the contact law inside the FE step brings it within the limit."""
    row = next(r for r in statistics_table(cosim55, monolithic55)
               if (r["pantograph"], r["quantity"]) == ("trailing", "min_N"))
    assert abs(row["rel_diff"]) <= TOLERANCE["min_N"], row


# -- short case: error against the FE step, interpolation -----------------------------------
@pytest.fixture(scope="module")
def short55(static55):
    return replace(no_files(load_simulation(MONO_FILE)), distance=60.0)


@pytest.fixture(scope="module")
def short_cosim_1ms(short55, static55):
    return simulate(with_solver(short55, mode="cosim"), static=static55)


@pytest.fixture(scope="module")
def coupled_and_monolithic(static55):
    """Co-simulation and monolithic runs over 20 m at h, h/2, h/4: {(mode, k): result}. Newton at
    1e-5, where the figures below were measured: at the ANCF default 1e-4 Newton's own error is of
    the size of the coupling error at h/4 (0.0036 N RMS) and the fitted order no longer measures
    the coupling."""
    cfg = replace(no_files(load_simulation(MONO_FILE)), distance=20.0)
    h = cfg.solver.time_step
    return {(mode, k): simulate(with_solver(cfg, mode=mode, time_step=h / k, newton_tolerance=1e-5), static=static55)
            for mode in ("cosim", "monolithic") for k in (1, 2, 4)}


@pytest.mark.extended
def test_the_coupling_error_falls_at_second_order_in_the_fe_step(coupled_and_monolithic):
    """The co-simulation's own error, against the monolithic run at the same step h, sample by
    sample: its sources are the strip's motion predicted over the FE step (cubic Hermite, O(h^4) a
    step where smooth, O(h^3) over the few steps with a kink of the contact force) and the
    pantograph integrated by DOPRI5 instead of the monolithic run's second-order generalized-alpha,
    so it falls at order 2: fitted over h, h/2, h/4 (measured 2.05: 0.062, 0.017, 0.0036 N RMS,
    100x below the integrator's own error). Tolerance 0.3: the pairwise orders are 1.9 and 2.2 (a
    kink's step moves); a coupling a step late (the "lagged" scheme) measured 0.92 and 0.99
    (docs/cosimulation.md)."""
    runs = coupled_and_monolithic
    h = runs["cosim", 1].config.solver.time_step
    err = [float(np.sqrt(np.mean(np.concatenate([(a.force - b.force) ** 2 for a, b in
                                                 zip(runs["cosim", k].strips, runs["monolithic", k].strips)]))))
           for k in (1, 2, 4)]
    rate = np.polyfit(np.log([h, h / 2, h / 4]), np.log(err), 1)[0]
    print(f"\ncoupling error (cosim vs monolithic at the same step): {', '.join(f'{e:.4f}' for e in err)} N; "
          f"fitted order {rate:.2f}")
    assert rate == pytest.approx(2.0, abs=0.3)


@pytest.fixture(scope="module")
def short_mono_1ms(short55, static55):
    return simulate(short55, static=static55)


@pytest.mark.extended
def test_contact_law_in_the_fe_step_couples_closer_than_a_predicted_force(short55, static55, short_cosim_1ms,
                                                                           short_mono_1ms):
    """Coupling error = co-simulation vs monolithic at the same h: the "strip" coupling (contact law
    in the FE Newton loop, strip motion predicted) against the fixed, extrapolated force."""
    force_cfg = with_solver(short55, mode="cosim")
    force = cosim_solver.run(force_cfg, RunScaffold(force_cfg), static55, coupling="force")
    e_strip = force_difference_rms(short_cosim_1ms, short_mono_1ms)
    e_force = force_difference_rms(force, short_mono_1ms)
    info = short_cosim_1ms.info
    print(f"\ncoupling error at 1 ms: strip {e_strip:.3f} N, force {e_force:.3f} N; FE load vs MB force at the "
          f"coupling times: RMS {info['force_mismatch_rms_N']:.4f} N, max {info['force_mismatch_max_N']:.3f} N "
          f"(force coupling: {force.info['force_mismatch_rms_N']:.3f} N, {force.info['force_mismatch_max_N']:.2f} N)")
    assert info["coupling"] == "strip" and force.info["coupling"] == "force"
    assert e_strip < 0.5 * e_force
    assert info["force_mismatch_rms_N"] < 0.5 * force.info["force_mismatch_rms_N"]


@pytest.mark.extended
def test_linear_and_hermite_interpolation_both_run_close_to_each_other(short55, static55, short_cosim_1ms):
    linear = simulate(with_solver(short55, mode="cosim", interpolation="linear"), static=static55)
    diff = force_difference_rms(linear, short_cosim_1ms)
    mean = float(np.mean(short_cosim_1ms.total_force("leading")))
    print(f"\nlinear vs Hermite interface: RMS filtered force difference {diff:.4f} N (mean force {mean:.0f} N)")
    assert 0.0 < diff < 0.01 * mean  # the option takes effect, and changes little at 1 ms


def test_cosim_runs_through_the_run_command_pipeline(tmp_path):
    full = load_simulation(COSIM_FILE)
    cfg = replace(full, pantographs=full.pantographs[:1], distance=15.0,
                  analysis=replace(full.analysis, section=(215.0, 225.0)))
    seen = []
    summary = run_to_folder(cfg, tmp_path / "out", progress=lambda t, x: seen.append((t, x)))
    assert summary["solver"] == "cosim"
    assert (tmp_path / "out" / "summary.json").exists() and (tmp_path / "out" / "solution.sol").exists()
    assert seen and seen[-1][1] == pytest.approx(210.0 + cfg.speed * seen[-1][0])
    assert summary["pantographs"][0]["stats"]["mean_N"] > 0


def test_a_diverging_cosim_names_time_position_and_what_to_try(short55, static55):
    # a 20 ms FE step through a stiff contact: the staggered coupling blows up
    cfg = replace(with_solver(short55, mode="cosim", time_step=0.02),
                  contact=replace(short55.contact, stiffness=2e6))
    with pytest.raises(SolverError, match=r"diverged at t = .* x = .* m .*time_step"):
        simulate(cfg, static=static55)


@pytest.mark.extended
def test_multibody_pantograph_cosim_follows_the_monolithic_run():
    """The linkage has joints: the MB side falls back to implicit sub-steps and still agrees."""
    from pantocat.config.pantograph import load_pantograph
    from pantocat.config.simulation import PantographPlacement
    from tests.conftest import MODELS

    model = load_pantograph(MODELS / "pantographs" / "generic-highspeed-multibody.yaml")
    cfg = replace(no_files(load_simulation(MONO_FILE)), pantographs=(PantographPlacement("mb", model, 210.0),),
                  distance=20.0)
    static = find_static_equilibrium(cfg.catenary, cfg.solver.element_length, n_probes=2)
    m = simulate(cfg, static=static)
    c = simulate(with_solver(cfg, mode="cosim"), static=static)
    diff = force_difference_rms(c, m)
    mean = float(np.mean(m.total_force("mb")))
    print(f"\nmultibody: MB side {c.info['mb_method']}, RMS filtered difference {diff:.2f} N, "
          f"cost {c.wall_time['dynamics']:.1f} s vs {m.wall_time['dynamics']:.1f} s")
    assert c.info["mb_method"] == "generalized-alpha"
    assert np.mean(c.total_force("mb")) == pytest.approx(mean, rel=0.02)
    assert diff < 0.03 * mean
    assert set(c.signals["mb"]) == set(m.signals["mb"])
