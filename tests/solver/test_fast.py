"""The fast solver (mode: fast) against Exudyn's monolithic solver on the same tensioned-beam model."""
from dataclasses import replace

import numpy as np
import pytest

from pantocat.catenary.statics import find_static_equilibrium
from pantocat.config.simulation import load_simulation, with_mode
from pantocat.post.compare import force_difference_rms, statistics_table
from pantocat.solver.registry import simulate
from tests.conftest import STUDIES


def with_solver(cfg, **kw):
    return replace(cfg, solver=replace(cfg.solver, **kw))


def fast(cfg, **kw):
    return replace(cfg, solver=replace(with_mode(cfg.solver, "fast"), **kw))


@pytest.fixture(scope="module")
def case():
    """EN 50318 line at 300 km/h over 80 m (the pantograph passes droppers and a support)."""
    cfg = load_simulation(STUDIES / "en50318-300kmh.yaml")
    cfg = replace(cfg, output=replace(cfg.output, solution_file=False), distance=80.0,
                  analysis=replace(cfg.analysis, section=(20.0, 88.0)))
    return cfg, find_static_equilibrium(cfg.catenary, cfg.solver.element_length, n_probes=1)


@pytest.fixture(scope="module")
def linear(case):
    cfg, static = case
    return simulate(replace(cfg, solver=with_mode(cfg.solver, "fast")), static=static)


def test_linear_solver_reproduces_exudyn_on_the_same_model(case, linear):
    """Same wires, same integrator: Exudyn's monolithic run with tensioned-beam wires and the fast
    solver agree sample by sample. They differ only where they linearise: Exudyn about the ANCF
    state under the pantograph, the fast solver about the unloaded state with the pantograph's
    force applied to the linear model (measured: 0.21 N RMS on 115 N, mean +0.05 %, sigma -0.03 %)."""
    cfg, static = case
    exudyn = simulate(with_solver(cfg, wire_model="tensioned_beam"), static=static)
    rms = force_difference_rms(linear, exudyn)
    mean = float(np.mean(exudyn.total_force("pantograph")))
    rows = {r["quantity"]: r for r in statistics_table(linear, exudyn)}
    print(f"\nfast vs Exudyn: RMS of the filtered force difference {rms:.4f} N (mean {mean:.1f} N); "
          + ", ".join(f"{q} {100 * r['rel_diff']:+.3f} %" for q, r in rows.items()))
    print(f"dynamics wall time: fast {linear.wall_time['dynamics']:.2f} s, Exudyn {exudyn.wall_time['dynamics']:.2f} s; "
          f"Newton iterations per step {linear.newton_iterations / linear.steps:.2f} vs "
          f"{exudyn.newton_iterations / exudyn.steps:.2f}")
    assert rms < 5e-3 * mean
    assert abs(rows["std_N"]["rel_diff"]) < 2e-3 and abs(rows["mean_N"]["rel_diff"]) < 2e-3
    du = np.abs(linear.support_uplift - exudyn.support_uplift)
    print(f"uplift at the supports: largest difference {1e3 * du.max():.3f} mm")
    assert du.max() < 1e-3


def test_newton_with_the_low_rank_tangent_needs_about_one_solve_per_step(linear):
    """The contacts' and slack droppers' tangent enters through Woodbury: Newton converges in about
    one back-substitution per step (a fixed-point iteration on them needs ~3.5)."""
    assert linear.newton_iterations / linear.steps < 1.2


def test_linear_solver_converges_at_second_order_in_the_time_step(case):
    """Generalized-alpha is second order; the non-smooth events (slack droppers, the strip crossing
    elements, C1 there) are finitely many over the run, so they keep that order. The error of the
    contact force sample by sample against h/64, at h/2, h/4, h/8: fitted order 2 (measured 1.96:
    2.20, 0.60, 0.146 N RMS). The tolerance 0.2 takes the reference's own error (1/64 of the
    finest's: +2 % there, -0.01 on the rate) and the pre-asymptotic h/2 point; a first-order error
    (a load a step late, a wrong predictor) fits 1. (The 20 Hz filtered force, interpolated between
    grids by force_difference_rms, converges at about first order: 5.2, 2.9, 1.4 N.)"""
    cfg, static = case
    cfg = replace(cfg, distance=40.0)
    h = cfg.solver.time_step
    runs = {k: simulate(fast(cfg, time_step=h / k), static=static) for k in (2, 4, 8, 64)}
    steps = [h / k for k in (2, 4, 8)]
    err = [float(np.sqrt(np.mean((runs[k].strips[0].force - runs[64].strips[0].force[::64 // k]) ** 2)))
           for k in (2, 4, 8)]
    rate = np.polyfit(np.log(steps), np.log(err), 1)[0]
    print(f"\nRMS error of the contact force against h/64: {', '.join(f'{e:.4f}' for e in err)} N; fitted order {rate:.2f}")
    assert rate == pytest.approx(2.0, abs=0.2)


def test_linear_solver_keeps_the_static_state_at_rest(case):
    """The start state is an exact equilibrium of the linear model: at 1 um/s (0.2 s) the contact
    force and the wire at the supports do not move."""
    cfg, static = case
    slow = replace(fast(cfg), speed=1e-6, distance=2e-7)
    r = simulate(slow, static=static)
    f = r.total_force("pantograph")
    assert np.max(np.abs(f - f[0])) < 1e-6 * abs(f[0])
    assert np.max(np.abs(r.support_uplift - r.support_uplift[0])) < 1e-9


def test_fast_study_runs_through_the_run_pipeline(tmp_path):
    """studies/en50318-300kmh-fast.yaml is the default case with `mode: fast` (and its name); it
    writes the run files, no viewer file (and removes a stale one), over a shortened run."""
    import json

    import yaml

    from pantocat.studies.run import run_to_folder

    fast, default = (yaml.safe_load((STUDIES / f).read_text()) for f in ("en50318-300kmh-fast.yaml", "en50318-300kmh.yaml"))
    assert fast["solver"].pop("mode") == "fast" and fast.pop("name") != default.pop("name")
    assert fast == default
    cfg = load_simulation(STUDIES / "en50318-300kmh-fast.yaml")
    cfg = replace(cfg, distance=60.0, analysis=replace(cfg.analysis, section=(20.0, 68.0)))
    (tmp_path / "solution.sol").write_text("stale")
    summary = run_to_folder(cfg, tmp_path)
    for name in ("summary.json", "timeseries.csv", "contact_force.png", "uplift.png", "resolved_config.json"):
        assert (tmp_path / name).is_file(), name
    assert not (tmp_path / "solution.sol").exists()
    assert json.loads((tmp_path / "summary.json").read_text())["pantographs"][0]["stats"]["mean_N"] == \
        pytest.approx(summary["pantographs"][0]["stats"]["mean_N"])
    assert 100 < summary["pantographs"][0]["stats"]["mean_N"] < 140
