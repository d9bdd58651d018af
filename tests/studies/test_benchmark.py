"""`pantocat bench` machinery (quick mode): every case runs in its own process and reports."""
import math

import pytest

from pantocat.studies.benchmark import benchmark


# every bench case in its own process (about fifteen runs): the extended tier; the bench's timing
# from outside stays in the default tier (the process and sweep tests below)
@pytest.mark.extended
def test_quick_benchmark_reports_every_case():
    r = benchmark(quick=True)
    names = {"en50318_300kmh", "spans_5", "spans_10", "spans_20", "two_pantographs"}
    assert set(r["cases"]) == ({f"{s}/{n}" for s in ("monolithic", "fast") for n in names}
                               | {"monolithic/en50318_300kmh_3d", "fast/en50318_300kmh_3d", "fast/spans_50",
                                  "fast/spans_50_four_pantographs"})
    assert r["cost_3d_over_planar"]["wall_s"] > 0
    for name, c in r["cases"].items():
        assert "error" not in c, (name, c)
        assert c["rtf"] == pytest.approx(c["wall_s"] / c["simulated_s"])
        assert c["steps"] > 0 and c["newton_per_step"] >= 1 and c["peak_memory_MiB"] > 10
    assert r["cases"]["fast/two_pantographs"]["pantographs"] == 2
    assert all(math.isfinite(e) for e in r["cost_exponent_5_to_20_spans"].values())
    targets = r["targets"]  # the figures against their targets, each from this run's own cases
    assert targets["fast_cost_exponent"]["spans"] == [5, 10, 20, 50] and math.isfinite(targets["fast_cost_exponent"]["value"])
    assert r["cases"]["fast/spans_50_four_pantographs"]["pantographs"] == 4
    assert targets["fast_peak_memory_50_spans_4_pantographs_MiB"]["value"] == \
        r["cases"]["fast/spans_50_four_pantographs"]["peak_memory_MiB"]
    assert targets["fast_dynamics_ms_per_step"]["value"] == pytest.approx(
        1e3 * r["cases"]["fast/en50318_300kmh"]["dynamics_s"] / r["cases"]["fast/en50318_300kmh"]["steps"])
    # the fast solver runs the same physics: the same mean force within 1 %
    for n in names | {"en50318_300kmh_3d"}:
        assert r["cases"][f"fast/{n}"]["mean_force_N"] == pytest.approx(r["cases"][f"monolithic/{n}"]["mean_force_N"], rel=0.01)
    step = targets["fast_3d_dynamics_ms_per_step"]  # 3D against planar, both from this run
    assert step["ratio"] == pytest.approx(step["ms_3d"] / step["planar"])


def test_the_3d_figures_are_ratios_of_numbers_measured_in_the_same_run():
    from pantocat.studies.benchmark import three_d_figures

    processes = {"fast/en50318-300kmh-fast --statistics-only": {"process_cpu_s": 2.0, "process_rtf": 0.3},
                 "fast/en50318-300kmh-3d-fast --statistics-only": {"process_cpu_s": 3.2, "process_rtf": 0.7}}
    cases = {"fast/en50318_300kmh": {"dynamics_ms_per_step": 0.08}, "fast/en50318_300kmh_3d": {"dynamics_ms_per_step": 0.2}}
    f = three_d_figures(cases, processes)
    assert f["fast_3d_over_planar_process_cpu"] == {"value": pytest.approx(1.6), "target": 1.5}
    assert f["fast_3d_process_rtf_statistics_only"] == {"value": 0.7, "target": 0.6}
    assert f["fast_3d_dynamics_ms_per_step"]["ratio"] == pytest.approx(2.5)
    assert three_d_figures(cases, {}).keys() == {"fast_3d_dynamics_ms_per_step"}  # no process timed: no ratio


@pytest.fixture
def this_checkout(monkeypatch):
    """The timed processes import this checkout, as the tests do (``run_cli``): the package installed
    beside it is another copy, whose fast-solver step numba compiles and caches once more."""
    from tests.conftest import ROOT

    monkeypatch.setenv("PYTHONPATH", str(ROOT))


def test_the_whole_run_process_is_timed_from_outside(this_checkout):
    """`pantocat run --statistics-only` as a subprocess: the wall time covers interpreter start and
    imports (more than the run's own dynamics), and only the summary files are written."""
    from pantocat.studies.benchmark import time_process

    from pantocat.config.registry import KINDS
    from pantocat.config.simulation import load_simulation
    from pantocat.pantograph import mean_contact_force

    r = time_process("en50318-300kmh-fast", statistics_only=True, repeats=2)
    assert "error" not in r, r
    assert len(r["process_wall_all_s"]) == 2 and r["process_rtf_min"] <= r["process_rtf"]
    assert r["simulated_s"] == pytest.approx(4.32, rel=0.01)
    assert r["process_rtf"] == pytest.approx(r["process_wall_s"] / r["simulated_s"])
    assert r["process_wall_s"] > 0.5  # an interpreter, Exudyn and numba cannot start faster
    # the run behind the timing is the real one: its mean contact force is the pantograph's force
    # balance (static uplift + aerodynamic force at the study's speed) within 1 %
    cfg = load_simulation(KINDS["study"] / "en50318-300kmh-fast.yaml")
    assert r["mean_force_N"] == pytest.approx(mean_contact_force(cfg.pantographs[0].model, cfg.speed), rel=0.01)


def test_a_statistics_only_run_writes_the_summary_and_resumes(tmp_path):
    from dataclasses import replace

    from pantocat.config.simulation import load_simulation
    from pantocat.studies.run import run_or_resume
    from tests.conftest import STUDIES

    cfg = load_simulation(STUDIES / "en50318-300kmh-fast.yaml")
    cfg = replace(cfg, distance=40.0, analysis=replace(cfg.analysis, section=(15.0, 50.0)),
                  output=replace(cfg.output, files="statistics"))
    summary, resumed = run_or_resume(cfg, tmp_path / "case")
    assert not resumed and summary["pantographs"][0]["stats"]["mean_N"] > 50
    assert sorted(p.name for p in (tmp_path / "case").iterdir()) == ["resolved_config.json", "summary.json"]
    again, resumed = run_or_resume(cfg, tmp_path / "case")
    assert resumed and again["pantographs"] == summary["pantographs"]


def test_a_sweep_is_timed_from_outside_in_cases_per_hour(this_checkout):
    from pantocat.studies.benchmark import time_sweep

    r = time_sweep(cases=2, workers=0)
    assert "error" not in r, r
    assert r["cases_per_hour"] == pytest.approx(3600.0 * 2 / r["wall_s"])
    assert 0 < r["cpu_s"] and r["wall_s"] > 1.0  # two whole EN runs and an interpreter


@pytest.mark.extended
def test_the_flexible_cost_figure_runs_both_pantographs_side_by_side():
    """`pantocat bench --flexible` (quick): the fully flexible and the rigid multibody pantograph on
    the same 3D stretch, each in its own process; the ratio is formed from this run's own timings.
    (10 m from the start is the pantographs' settling transient: their forces are compared on the
    whole line in tests/solver/test_multibody_flexible3d.py, not here.)"""
    from pantocat.studies.benchmark import flexible_figure

    r = flexible_figure(quick=True, repeats=1)
    rigid, flexible = r["runs"]["rigid"][0], r["runs"]["flexible"][0]
    assert "error" not in rigid and "error" not in flexible, r
    assert r["dynamics_ratio"]["value"] == pytest.approx(flexible["dynamics_s"] / rigid["dynamics_s"])
    assert flexible["steps"] == rigid["steps"] and r["distance_m"] == 10.0
