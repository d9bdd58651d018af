"""Any pantograph on the fast catenary (mode: fast_cosim), planar and 3D: against the fast solver's
own lumped chain on the same linear catenary, and against the monolithic ANCF run with the
multibody pantograph."""
from dataclasses import replace

import numpy as np
import pytest

from pantocat.config.simulation import ContactLaw, load_simulation, with_mode
from pantocat.config.solvers import SOLVERS
from pantocat.config.three_d import LateralInput
from pantocat.pantograph.head3d import ON_HORN, ON_STRIP
from pantocat.post.compare import force_difference_rms, statistics_table
from pantocat.solver.registry import simulate
from tests.conftest import STUDIES


def _short(cfg, distance, spans=3):
    cat = cfg.catenary
    cat = replace(cat, span_lengths=cat.span_lengths[:spans], dropper_positions=cat.dropper_positions[:spans],
                  presag_at_droppers=cat.presag_at_droppers[:spans])
    return replace(cfg, catenary=cat, distance=distance, output=replace(cfg.output, solution_file=False),
                   analysis=replace(cfg.analysis, section=(25.0, 10.0 + distance)))


def _rel(a, b):
    return {row["quantity"]: row["rel_diff"] for row in statistics_table(a, b)}


def test_a_lumped_pantograph_in_exudyn_on_the_fast_catenary_matches_the_fast_solvers_own_chain():
    """Same catenary matrices, same chain (once as pantocat's coordinates, once as an Exudyn system
    integrated by DOPRI5 and coupled each step): they differ by the coupling error only."""
    cfg = _short(load_simulation(STUDIES / "en50318-300kmh-fast.yaml"), 70.0)
    own = simulate(cfg)
    cosim = simulate(replace(cfg, solver=with_mode(cfg.solver, "fast_cosim")))
    mean = float(np.mean(own.total_force("pantograph")))
    rms = force_difference_rms(cosim, own)
    rel = _rel(cosim, own)
    print(f"\nfast_cosim vs fast: RMS {rms:.3f} N on {mean:.1f} N; {rel}")
    assert rms < 3e-3 * mean
    assert abs(rel["mean_N"]) < 1e-3 and abs(rel["std_N"]) < 5e-3
    assert cosim.info["force_mismatch_rms_N"] < 0.05  # action and reaction agree at the coupling times
    up = np.abs(cosim.support_uplift - own.support_uplift).max()
    assert up < 2e-4


def test_the_multibody_pantograph_on_the_fast_catenary_matches_the_monolithic_ancf_run():
    """The shipped multibody study, short line: mean 1 %, sigma 3 %, max and min 5 % (the issue's
    acceptance for the whole run; measured on 50 m: see docs/performance.md)."""
    cfg = _short(load_simulation(STUDIES / "en50318-300kmh-multibody.yaml"), 50.0)
    fast = load_simulation(STUDIES / "en50318-300kmh-multibody-fast.yaml")
    assert fast.solver.mode == "fast_cosim"
    ancf = simulate(cfg)
    on_fast = simulate(replace(cfg, solver=with_mode(cfg.solver, "fast_cosim")))
    rel = _rel(on_fast, ancf)
    print(f"\nmultibody on the fast catenary vs monolithic ANCF: {rel}; dynamics "
          f"{on_fast.wall_time['dynamics']:.2f} s vs {ancf.wall_time['dynamics']:.2f} s")
    assert abs(rel["mean_N"]) < 0.01 and abs(rel["std_N"]) < 0.03
    assert abs(rel["max_N"]) < 0.05 and abs(rel["min_N"]) < 0.05
    assert set(on_fast.signals) == set(ancf.signals)  # the pantograph's own signals are recorded too


def test_the_solver_takes_every_pantograph_kind_but_no_friction():
    cfg = load_simulation(STUDIES / "en50318-300kmh-multibody-fast.yaml")
    spec = SOLVERS["fast_cosim"]
    assert spec.problems(cfg.pantographs, cfg.contact, "tensioned_beam") == []
    problems = spec.problems(cfg.pantographs, ContactLaw(friction=0.2), "tensioned_beam")
    assert [key for key, _ in problems] == ["mode"]
    with pytest.raises(Exception, match="friction"):
        simulate(replace(cfg, contact=ContactLaw(friction=0.2)))


def test_a_pantograph_with_strip_bushings_runs_in_both_cosimulations_as_monolithic():
    """Strips on bushings and carriers (issue 12): the co-simulations build the pantograph in their
    own system, its node list grown by the carriers; on 30 m they follow the monolithic run (mean
    and sigma 1 %, extremes 3 %; measured 0.05 %, 0.06-0.09 %, 0.4-0.7 %)."""
    from pantocat.config.pantograph import load_pantograph
    from tests.conftest import MODELS

    model = load_pantograph(MODELS / "pantographs" / "generic-highspeed-multibody-bushings.yaml")
    cfg = _short(load_simulation(STUDIES / "en50318-300kmh-multibody.yaml"), 30.0)
    cfg = replace(cfg, pantographs=(replace(cfg.pantographs[0], model=model),))
    mono = simulate(cfg)
    for mode in ("cosim", "fast_cosim"):
        run = simulate(replace(cfg, solver=with_mode(cfg.solver, mode)))
        rel = _rel(run, mono)
        print(f"\nbushings, {mode} vs monolithic: {rel}")
        assert abs(rel["mean_N"]) < 0.01 and abs(rel["std_N"]) < 0.01
        assert abs(rel["max_N"]) < 0.03 and abs(rel["min_N"]) < 0.03
        assert {"front_bushing_stroke_m", "rear_bushing_stroke_m"} <= set(run.signals["multibody"])


# -- in 3D -----------------------------------------------------------------------------------------
def _short3d(study: str, start: float, distance: float, offset: float, spans: int | None = None):
    """A 3D study from ``start`` over ``distance``, the pantograph's centre line ``offset`` (m) off the
    track's; ``spans``: the first spans of the line only (their stagger with them)."""
    cfg = load_simulation(STUDIES / study)
    cat = cfg.catenary
    if spans is not None:
        lat = replace(cat.lateral, contact_wire=cat.lateral.contact_wire[:spans + 1],
                      messenger_wire=cat.lateral.messenger_wire[:spans + 1])
        cat = replace(cat, span_lengths=cat.span_lengths[:spans], dropper_positions=cat.dropper_positions[:spans],
                      presag_at_droppers=cat.presag_at_droppers[:spans], lateral=lat)
    pl = replace(cfg.pantographs[0], start=start, lateral=LateralInput(offset))
    return replace(cfg, catenary=cat, pantographs=(pl,), distance=distance, output=replace(cfg.output, solution_file=False),
                   analysis=replace(cfg.analysis, section=(start, start + distance)))


def test_in_3d_a_lumped_pantograph_in_exudyn_on_the_fast_catenary_matches_the_fast_solvers_own_chain():
    """The 3D fast line (one staggered span), the lumped EN pantograph's centre line 0.68 m off the
    track's so that the wire runs from the strip onto the horn: once the fast solver's own chain,
    once an Exudyn system coupled each step, the head surface on both sides. Measured: zones the same
    step by step, lateral position within 1.4e-5 m, horn force 46.5 against 45.1 N; the force differs
    by 4.9 N in the first steps (the same in the planar case: the two chains' start) and by at most
    1.2 N (2.1 %) after 10 ms."""
    cfg = _short3d("en50318-300kmh-3d-fast.yaml", 10.0, 4.0, 0.68, spans=1)
    own = simulate(cfg)
    cosim = simulate(replace(cfg, solver=with_mode(cfg.solver, "fast_cosim")))
    assert cosim.info["dimensions"] == 3 and cosim.info["force_mismatch_rms_N"] < 0.05
    a, b = own.strips[0], cosim.strips[0]
    assert np.array_equal(a.zone, b.zone) and set(a.zone) == {ON_STRIP, ON_HORN}  # both parts of the head
    assert np.max(np.abs(a.lateral - b.lateral)) < 1e-4
    assert np.max(np.abs(b.lateral_force)) == pytest.approx(np.max(np.abs(a.lateral_force)), rel=0.05)
    assert np.max(np.abs(a.lateral_force)) > 10.0  # the horn pushes the wire sideways: the check has teeth
    mean = float(np.mean(a.force))
    after = own.time >= 0.01
    assert np.max(np.abs(a.force - b.force)[after]) < 0.03 * mean
    assert np.max(np.abs(own.support_uplift - cosim.support_uplift)) < 1e-4


@pytest.mark.extended
def test_in_3d_the_multibody_pantograph_on_the_fast_catenary_matches_the_monolithic_3d_run():
    """The shipped 3D study on the fast catenary against the 3D monolithic ANCF run over its first
    170 m (the supports at 60, 120 and 180 m, stagger -0.2, +0.2, -0.2 m; two spans analysed): the
    figures asked of the whole run (mean 1 %, sigma 3 %, max/min 5 %, lateral contact position 5 mm
    at every support). The whole run's: docs/multibody-pantograph.md (mean +0.02 %, sigma +0.29 %,
    max +0.57 %, min -1.04 %, lateral within 0.001 mm at the supports)."""
    cfg = load_simulation(STUDIES / "en50318-300kmh-multibody-3d-fast.yaml")
    assert cfg.solver.mode == "fast_cosim" and cfg.dimensions == 3
    cfg = replace(cfg, distance=170.0, output=replace(cfg.output, solution_file=False),
                  analysis=replace(cfg.analysis, section=(60.0, 180.0)))
    on_fast = simulate(cfg)
    mono = simulate(replace(cfg, solver=with_mode(cfg.solver, "monolithic")))
    rel = _rel(on_fast, mono)
    print(f"\n3D multibody on the fast catenary vs monolithic 3D ANCF, 170 m: {rel}")
    assert abs(rel["mean_N"]) < 0.01 and abs(rel["std_N"]) < 0.03
    assert abs(rel["max_N"]) < 0.05 and abs(rel["min_N"]) < 0.05
    supports = [x for x in cfg.catenary.support_x if 10.0 < x <= 180.0]
    assert len(supports) == 3
    for a, b in zip(on_fast.strips, mono.strips):
        x = on_fast.positions[a.pantograph] + a.x_offset
        at = [int(np.argmin(np.abs(x - s))) for s in supports]
        print(f"{a.strip}: lateral at the supports {b.lateral[at]} m, largest difference "
              f"{np.max(np.abs(a.lateral[at] - b.lateral[at])):.2e} m")
        assert np.max(np.abs(a.lateral[at] - b.lateral[at])) < 5e-3
        assert np.all(np.abs(np.abs(b.lateral[at]) - 0.2) < 5e-3)  # at the zig-zag's turns: the check has teeth
        assert np.array_equal(a.zone, b.zone)
    assert set(on_fast.signals) == set(mono.signals)
