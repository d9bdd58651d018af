"""Doubtful results are flagged (``warnings: [{code, message, where}]``) without failing the run:
each check on a result built to trip it and on one built not to, and once through a real run."""
from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest
import yaml

from pantocat import cli
from pantocat.config.simulation import load_simulation
from pantocat.post.warnings import run_warnings
from pantocat.solver.result import RunResult, StripSeries
from tests.conftest import MODELS, STUDIES


def _result(cfg, force: float = 150.0, steps: int | None = None) -> RunResult:
    dt = cfg.solver.time_step
    n = round(cfg.duration / dt)
    t = np.arange(n + 1) * dt
    strips = [StripSeries(p.name, s.name, s.x_offset, np.full(n + 1, force), np.zeros(n + 1))
              for p in cfg.pantographs for s in p.model.strips]
    return RunResult(config=cfg, time=t, positions={p.name: p.start + cfg.speed * t for p in cfg.pantographs},
                     strips=strips, support_x=np.array(cfg.catenary.support_x),
                     support_uplift=np.zeros((n + 1, len(cfg.catenary.support_x))), wall_time={"dynamics": 1.0},
                     steps=n if steps is None else steps, newton_iterations=3 * n)


@pytest.fixture(scope="module")
def en50318():
    return load_simulation(STUDIES / "en50318-300kmh.yaml")


def _codes(result) -> list[str]:
    return [w["code"] for w in run_warnings(result)]


def test_the_reference_run_as_shipped_has_no_doubt(en50318):
    assert _codes(_result(en50318)) == []


def test_step_reductions_are_flagged(en50318):
    planned = round(en50318.duration / en50318.solver.time_step)
    assert _codes(_result(en50318, steps=planned + 1)) == []
    [w] = run_warnings(_result(en50318, steps=int(1.2 * planned)))
    assert w["code"] == "step_reductions" and w["where"] == "solver.time_step"


def test_an_analysis_section_shorter_than_two_spans_is_flagged(en50318):
    cfg = replace(en50318, analysis=replace(en50318.analysis, section=(240.0, 330.0)))  # 1.5 spans of 60 m
    [w] = run_warnings(_result(cfg))
    assert w["code"] == "short_section" and w["where"] == "analysis.section"


def test_a_filter_above_a_tenth_of_the_sampling_rate_is_flagged(en50318):
    assert _codes(_result(replace(en50318, analysis=replace(en50318.analysis, filter_hz=99.0)))) == []
    assert _codes(_result(replace(en50318, analysis=replace(en50318.analysis, filter_hz=150.0)))) == ["filter_above_sampling"]


def test_a_mesh_coarser_than_the_accuracy_study_is_flagged(en50318):
    cfg = replace(en50318, solver=replace(en50318.solver, element_length=1.0))
    assert _codes(_result(cfg)) == ["coarse_mesh"]


def test_a_penetration_deep_against_the_head_stroke_is_flagged(tmp_path):
    sim = yaml.safe_load((STUDIES / "head-suspension-300kmh.yaml").read_text())
    sim["catenary"] = str(MODELS / "catenaries" / "benchmark-55m.yaml")
    sim["pantographs"][0]["model"] = str(MODELS / "pantographs" / "benchmark-3mass-two-strips-pneumatic.yaml")
    (tmp_path / "sim.yaml").write_text(yaml.safe_dump(sim))
    cfg = load_simulation(tmp_path / "sim.yaml")
    stroke = cfg.pantographs[0].model.head_suspension.stroke
    k = cfg.contact.stiffness
    assert "deep_penetration" not in _codes(_result(cfg, force=0.2 * stroke * k))
    [w] = [w for w in run_warnings(_result(cfg, force=0.3 * stroke * k)) if w["code"] == "deep_penetration"]
    assert f"'{cfg.pantographs[0].name}'" in w["where"]


def test_a_run_reports_its_doubts_in_the_summary_and_on_screen_and_still_succeeds(tmp_path, capsys):
    sim = {"name": "tiny", "catenary": str(MODELS / "catenaries" / "tram-trolley-30m.yaml"),
           "pantographs": [{"name": "p", "model": str(MODELS / "pantographs" / "benchmark-3mass.yaml"), "start": "40 m"}],
           "speed": "60 km/h", "distance": "6 m", "analysis": {"section": ["41 m", "45 m"]},
           "outputs": {"files": "statistics"}}
    (tmp_path / "sim.yaml").write_text(yaml.safe_dump(sim))
    assert cli.main(["run", str(tmp_path / "sim.yaml"), "--out", str(tmp_path / "out")]) == 0
    codes = [w["code"] for w in json.loads((tmp_path / "out" / "summary.json").read_text())["warnings"]]
    assert codes == ["short_section", "coarse_mesh"]  # 4 m of 30 m spans; the line's 1 m elements
    shown = capsys.readouterr().out
    assert "WARNING (short_section, analysis.section)" in shown and "WARNING (coarse_mesh" in shown
