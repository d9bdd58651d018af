"""The switch study: a turnout wire landing on the lumped 3D head at 30 km/h (studies/switch-30kmh.yaml
over the stretch where it meets the bow), guided, straddled or missed, and the same from the other side."""
import dataclasses
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from pantocat.config.switch import load_switch_study
from pantocat.studies.switch import run_switch

ROOT = Path(__file__).resolve().parents[2]
STUDY = ROOT / "studies/switch-30kmh.yaml"


def _study(landing_height=None, start=5.5, end=10.0):
    s = load_switch_study(STUDY)
    line = s.line if landing_height is None else dataclasses.replace(s.line, landing_height=landing_height)
    return dataclasses.replace(s, line=line, start=start, end=end)


@pytest.fixture(scope="module")
def passes():
    s = _study()
    return run_switch(s)["switch"], run_switch(s, mirror=True)["switch"]


def test_the_turnout_wire_meets_the_horn_first_and_is_guided_onto_the_strip(passes):
    w, _ = passes
    assert w["outcome"] == "guided"
    assert w["first_contact"]["part"] == "head/horn_right"           # it comes from the right
    assert w["landing"]["part"] == "head/strip"
    assert w["landing"]["time_s"] > w["first_contact"]["time_s"]
    assert w["min_horn_clearance_mm"] > 0                             # above the tip's underside
    assert w["peak_horn_normal_N"] > 20 and w["peak_horn_lateral_N"] > 5  # pushed up and sideways
    assert w["bow_lowest_mm"] < -0.5                                   # the horn presses the bow down


def test_the_mirrored_switch_gives_the_same_outcome_and_forces_within_1_percent(passes):
    w, m = passes
    assert m["outcome"] == w["outcome"]
    assert m["first_contact"]["part"] == "head/horn_left" and m["landing"]["part"] == "head/strip"
    assert m["landing"]["lateral_m"] == pytest.approx(-w["landing"]["lateral_m"], rel=0.01)
    for key in ("peak_horn_normal_N", "peak_horn_lateral_N", "peak_horn_along_track_N", "peak_strip_normal_N",
                "min_horn_clearance_mm", "bow_lowest_mm"):
        assert m[key] == pytest.approx(w[key], rel=0.01), key


def test_a_wire_coming_in_too_low_passes_under_the_horn_tip_straddled_without_force():
    w = run_switch(_study(landing_height=0.10, end=7.5))["switch"]
    assert w["outcome"] == "straddled"
    assert w["min_horn_clearance_mm"] < 0
    assert w["peak_horn_normal_N"] == 0.0          # no force signature: the clearance decides


def test_a_wire_high_above_the_bow_is_missed():
    w = run_switch(_study(landing_height=1.0, end=7.5))["switch"]
    assert w["outcome"] == "missed" and w["first_contact"] is None and w["landing"] is None


def _cli(args, cwd):
    env = {**os.environ, "EXUDYN_SUPPRESS_UI_WINDOW_OPEN": "1", "MPLBACKEND": "Agg", "PYTHONPATH": str(ROOT)}
    return subprocess.run([sys.executable, "-m", "pantocat", *args], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=120)


def test_bad_switch_input_exits_2_naming_file_and_key(tmp_path):
    line = yaml.safe_load((ROOT / "models/catenaries/switch/turnout-7.5deg.yaml").read_text())
    line["crossing"]["horizontal_incidence"] = "0 deg"
    (tmp_path / "line.yaml").write_text(yaml.safe_dump(line))
    study = yaml.safe_load(STUDY.read_text())
    study.update(catenary="line.yaml", pantograph=str(ROOT / "models/pantographs/en50318-2mass.yaml"))
    (tmp_path / "study.yaml").write_text(yaml.safe_dump(study))
    r = _cli(["switch", "study.yaml", "--out", "out"], tmp_path)
    assert r.returncode == 2, r.stderr
    assert "line.yaml: crossing.horizontal_incidence: 0 deg" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "out").exists()


def test_the_cli_writes_the_switch_block(tmp_path):
    study = yaml.safe_load(STUDY.read_text())
    study.update(catenary=str(ROOT / "models/catenaries/switch/turnout-7.5deg.yaml"),
                 pantograph=str(ROOT / "models/pantographs/en50318-2mass.yaml"), start="7.9 m", end="8.5 m")
    (tmp_path / "study.yaml").write_text(yaml.safe_dump(study))
    r = _cli(["switch", "study.yaml", "--out", "out", "--pictures"], tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "out/switch.png").stat().st_size > 10_000
    assert (tmp_path / "out/still_first_contact.png").stat().st_size > 5_000   # the ray-traced still
    block = json.loads((tmp_path / "out/summary.json").read_text())["switch"]
    assert block["first_contact"]["part"] == "head/horn_right"
    assert set(block) >= {"outcome", "landing", "min_horn_clearance_mm", "peak_horn_normal_N", "bow_lowest_mm"}


def test_a_contact_deeper_than_the_tube_and_a_wire_leaving_every_surface_are_reported():
    import numpy as np
    from pantocat.studies.switch import _warnings
    study = load_switch_study(STUDY)
    n = 6
    s = {"t": np.arange(n) * 1e-3, "x": 5.0 + np.arange(n) * 0.01}
    for part in ("turnout/head/strip", "turnout/head/horn_right"):
        s[f"{part}:gap"] = np.full(n, 0.01)
        s[f"{part}:normal"] = np.zeros(n)
    s["turnout/head/horn_right:gap"][2] = -0.013                   # 13 mm into a 12 mm tube
    s["turnout/head/strip:normal"][1:3] = 50.0                     # on the strip, then off everything
    out = _warnings(s, study, ["turnout/head/strip", "turnout/head/horn_right"], landed=1)
    assert any("horn_right: interpenetration 13.0 mm" in w and "t = 0.0020 s, x = 5.020 m" in w for w in out)
    assert any("left all contact surfaces at t = 0.0030 s, x = 5.030 m" in w for w in out)
