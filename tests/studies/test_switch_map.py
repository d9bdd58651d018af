"""The switch map: its cases (every combination, each wire coming in from outside the horns), a
finished case read back and not run again, the cost guard before the first case, bad input named
by file and key, and the head-suspension preload moving the bow by (share - preload) / k."""
import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from pantocat.config.switch import load_switch_map, load_switch_study
from pantocat.errors import ConfigError
from pantocat.studies import switch as switch_module
from pantocat.studies import switch_map as sm

ROOT = Path(__file__).resolve().parents[2]
STUDY = ROOT / "studies/switch-30kmh-multibody.yaml"
RIGID = ROOT / "models/pantographs/generic-highspeed-multibody.yaml"


def _map(tmp_path, grid, **more) -> Path:
    data = {"study": "switch-map", "switch": str(STUDY), "pantographs": {"rigid": str(RIGID)}, "grid": grid, **more}
    path = tmp_path / "map.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_every_combination_is_a_case_and_each_wire_comes_in_from_outside_the_horn_tips(tmp_path):
    m = load_switch_map(_map(tmp_path, {"horizontal_incidence": ["4 deg", "8 deg"], "vertical_incidence": ["2 deg"],
                                        "landing_height": ["0.1 m", "0.2 m"]}, preloads=["30 N", "50 N"]))
    cases = sm.map_cases_of(m)
    assert len(cases) == 2 * 2 * 2 and len({c.name for c in cases}) == 8
    tip = m.base.pantograph.horn_profile.bow_width / 2
    for c in cases:
        line = c.study.line
        assert line.turnout_at(c.study.start)[1] > tip            # the pass starts outside the tip
        assert line.turnout_at(0.0)[1] >= tip + sm.ANCHOR_OUTSIDE - 1e-9   # and so does the wire's anchor
        half = max(p.length for p in c.study.pantograph.strips) / 2
        assert line.turnout_at(c.study.end)[1] < half             # it ends with the wire over the strips
        assert all(b.suspension.preload == c.parameters["preload_N"] for b in c.study.pantograph.strip_bodies)


def _fake_pass(study, out=None, mirror=False, extra=None):
    """A pass's summary without running it: the resume is what is tested here."""
    summary = {"name": study.name, "wall_time": {"build_s": 0.0, "dynamics_s": 0.0},
               "switch": {"outcome": "guided" if study.line.horizontal_incidence > 6 * math.pi / 180 else "straddled",
                          "min_horn_clearance_mm": 1.0, "peak_horn_normal_N": 1.0, "bow_lowest_mm": 0.0}, **extra}
    Path(out).mkdir(parents=True, exist_ok=True)
    (Path(out) / "summary.json").write_text(json.dumps(summary))
    _fake_pass.calls += 1
    return summary


def test_a_finished_case_is_read_back_not_run_again_and_a_changed_case_runs(tmp_path, monkeypatch):
    monkeypatch.setattr(switch_module, "run_switch", _fake_pass)
    _fake_pass.calls = 0
    path = _map(tmp_path, {"horizontal_incidence": ["5 deg", "7 deg", "9 deg"], "vertical_incidence": ["2 deg"]})
    first = sm.run_map(load_switch_map(path), tmp_path / "out")
    assert _fake_pass.calls == 3 and not any(r["resumed"] for r in first["cases"])
    again = sm.run_map(load_switch_map(path), tmp_path / "out")
    assert _fake_pass.calls == 3 and all(r["resumed"] for r in again["cases"])
    (lim,) = again["limits"]
    assert (lim["straddled_up_to_deg"], lim["guided_from_deg"], lim["limit_deg"]) == pytest.approx((5.0, 7.0, 6.0))
    path = _map(tmp_path, {"horizontal_incidence": ["5 deg", "7 deg", "9 deg"], "vertical_incidence": ["2.5 deg"]})
    sm.run_map(load_switch_map(path), tmp_path / "out")
    assert _fake_pass.calls == 6                                  # another vertical incidence: new cases


def test_a_case_whose_solve_fails_is_run_at_half_the_step_then_a_failed_case_with_when_and_where(tmp_path, monkeypatch):
    from pantocat.errors import SolverError

    def failing(study, out=None, mirror=False, extra=None):
        deg = study.line.horizontal_incidence * 180 / math.pi
        if deg > 8 or (deg > 6 and study.time_step > 2e-4):   # 9 deg fails at both steps, 7 deg at the first
            raise SolverError(f"{study.name}: the dynamic solve failed at t = 0.4101 s, bow at x = 12.456 m")
        return _fake_pass(study, out, mirror, extra)
    monkeypatch.setattr(switch_module, "run_switch", failing)
    _fake_pass.calls = 0
    path = _map(tmp_path, {"horizontal_incidence": ["5 deg", "7 deg", "9 deg"], "vertical_incidence": ["2 deg"],
                           "time_step": ["0.4 ms"]})
    first = sm.run_map(load_switch_map(path), tmp_path / "out")
    rows = {round(r["horizontal_deg"]): r for r in first["cases"]}
    assert rows[7]["outcome"] != "failed" and rows[7]["time_step_s"] == pytest.approx(2e-4)   # retried, done
    assert rows[5]["time_step_s"] == pytest.approx(4e-4)
    failed = [r for r in first["cases"] if r["outcome"] == "failed"]
    assert len(failed) == 1 and "at 0.4 ms: " in failed[0]["error"] and "at 0.2 ms: " in failed[0]["error"]
    assert "t = 0.4101 s" in failed[0]["error"] and "x = 12.456 m" in failed[0]["error"]
    again = sm.run_map(load_switch_map(path), tmp_path / "out")
    assert _fake_pass.calls == 2 and all(r["resumed"] for r in again["cases"])
    assert {round(r["horizontal_deg"]): r["time_step_s"] for r in again["cases"]}[7] == pytest.approx(2e-4)


def test_a_map_beyond_the_study_limit_is_refused_before_it_starts_with_the_estimate(tmp_path):
    grid = {"horizontal_incidence": [f"{4 + k} deg" for k in range(10)],
            "vertical_incidence": [f"{1 + 0.25 * k} deg" for k in range(10)],
            "landing_height": [f"{0.1 + 0.01 * k:.2f} m" for k in range(10)], "time_step": ["5 us"]}
    path = _map(tmp_path, grid)
    with pytest.raises(ConfigError) as e:
        sm.run_map(load_switch_map(path), tmp_path / "out")
    (p,) = e.value.problems
    assert p.file == str(path) and p.path == "grid"
    assert "1000 cases of ~" in p.message and "more than a week" in p.message and "days" in p.message
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("key, value, where", [("horizontal_incidence", ["0 deg"], "grid.horizontal_incidence"),
                                               ("vertical_incidence", ["90 deg"], "grid.vertical_incidence")])
def test_an_incidence_of_0_or_90_deg_in_a_map_is_refused_naming_file_and_key(tmp_path, key, value, where):
    path = _map(tmp_path, {key: value})
    with pytest.raises(ConfigError) as e:
        load_switch_map(path)
    (p,) = e.value.problems
    assert p.file == str(path) and p.path.startswith(where)


def test_the_head_suspension_preload_moves_the_bow_and_its_horns_by_share_minus_preload_over_k():
    from pantocat.solver import switch as solver

    study = load_switch_study(STUDY)
    strip = study.pantograph.strip_bodies[0]
    share = study.line.main_wire.static_force / len(study.pantograph.strip_bodies)

    def horn_tip_height(pantograph):
        system = solver.build(dataclasses.replace(study, pantograph=pantograph))
        horn = next(c for c in system.contacts if c.name.endswith("/horn_right"))
        return np.asarray(horn.frame.place(horn.surface, system.mbs, 0.0)[0].points)[-1][1]

    moved = horn_tip_height(sm.with_preload(study.pantograph, 70.0)) - horn_tip_height(study.pantograph)
    assert moved == pytest.approx(-(70.0 - share) / strip.suspension.stiffness, rel=1e-3)
