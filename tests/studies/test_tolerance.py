"""The tolerance Monte Carlo study: cases drawn reproducibly from the study's distributions, run
through the sweep engine (resumable), summarised as percentiles and rank correlations."""
from dataclasses import replace

import numpy as np
import pytest

from pantocat.studies.tolerance import load_tolerance, run_tolerance, spearman, tolerance_cases, tolerance_figure
from tests.conftest import STUDIES

STUDY = STUDIES / "tolerance" / "en50318-300kmh-tolerance.yaml"


def test_cases_are_drawn_reproducibly_with_the_study_sigma():
    study = load_tolerance(STUDY)
    a, b = tolerance_cases(replace(study, cases=3)), tolerance_cases(replace(study, cases=3))
    assert [v for _, v in a] == [v for _, v in b]
    drawn = np.array([list(v.values()) for _, v in tolerance_cases(replace(study, cases=20))])
    droppers = drawn[:, :90].ravel()  # 10 spans of 9 droppers, then the 11 arms
    assert np.std(droppers) == pytest.approx(0.010, rel=0.1)
    assert np.std(drawn[:, 90:]) == pytest.approx(0.015, rel=0.25)
    cfg = a[0][0]
    assert len(cfg.catenary.defects) == 101 and {d.type for d in cfg.catenary.defects} == {"dropper_length", "steady_arm"}


def test_rank_correlation_is_spearmans():
    x = np.arange(10.0)
    assert spearman(x, x ** 3) == pytest.approx(1.0)
    assert spearman(x, -np.exp(x)) == pytest.approx(-1.0)
    assert spearman(x, np.ones(10)) == 0.0


def test_a_short_study_runs_resumes_and_reports(tmp_path):
    study = load_tolerance(STUDY)
    base = study.base
    base = replace(base, distance=30.0, output=replace(base.output, solution_file=False, files="statistics"),
                   analysis=replace(base.analysis, section=(19.0, 40.0)))
    study = replace(study, base=base, cases=4)
    result = run_tolerance(study, tmp_path)
    p = result["percentiles"]["std_N"]
    assert p["p5"] <= p["p50"] <= p["p95"]
    assert len(result["rows"]) == 4 and (tmp_path / "tolerance.json").is_file()
    assert all(-1.0 <= v <= 1.0 for v in result["rank_correlation_with_std"].values())
    assert 0.0 <= result["probability_meeting_limits"] <= 1.0
    # the errors change the runs: the cases' σ differ
    assert len({round(r["std_N"], 9) for r in result["rows"]}) == 4
    again = run_tolerance(study, tmp_path)  # every case folder is complete: read back, not run
    table = lambda res: np.array([[r[q] for q in sorted(r)] for r in res["rows"]])
    np.testing.assert_array_equal(table(again), table(result))
    tolerance_figure(result).savefig(tmp_path / "t.png")


def test_bad_tolerance_study_names_file_and_key(tmp_path):
    from pantocat.errors import ConfigError

    text = STUDY.read_text().replace("simulation: ../en50318-300kmh-fast.yaml",
                                     f"simulation: {STUDIES / 'en50318-300kmh-fast.yaml'}")
    (tmp_path / "t.yaml").write_text(text.replace("value: 10 mm", "value: -10 mm").replace("cases: 200", "cases: 1"))
    with pytest.raises(ConfigError) as err:
        load_tolerance(tmp_path / "t.yaml")
    text = str(err.value)
    assert "t.yaml: tolerances.dropper_length.value: must be >= 0 m" in text
    assert "t.yaml: cases: must be >= 2, got 1" in text
