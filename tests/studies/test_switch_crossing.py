"""A crossed switch on a full catenary: the turnout wire's chord from the main wire at the crossing,
bad input by file and key (default tier), and one short pass that lifts both wires (extended)."""
import math
from pathlib import Path

import pytest
import yaml

from pantocat.config.switch import load_switch_line, load_switch_study
from pantocat.errors import ConfigError

ROOT = Path(__file__).resolve().parents[2]
LINE = ROOT / "models/catenaries/switch/crossing-en50318.yaml"
STUDY = ROOT / "studies/switch-crossing-250kmh.yaml"
EN = ROOT / "models/catenaries/en50318-2002.yaml"


def _copy(tmp_path, line_edit=None, study_edit=None, catenary_edit=None):
    """The shipped study, switch and main line in tmp_path, each edited."""
    cat = yaml.safe_load(EN.read_text())
    (catenary_edit or (lambda d: None))(cat)
    (tmp_path / EN.name).write_text(yaml.safe_dump(cat))
    line = yaml.safe_load(LINE.read_text())
    line["main_wire"]["catenary"] = EN.name
    (line_edit or (lambda d: None))(line)
    (tmp_path / LINE.name).write_text(yaml.safe_dump(line))
    study = yaml.safe_load(STUDY.read_text())
    study.update(catenary=LINE.name, pantograph=str(ROOT / "models/pantographs/en50318-2mass.yaml"))
    (study_edit or (lambda d: None))(study)
    path = tmp_path / STUDY.name
    path.write_text(yaml.safe_dump(study))
    return path


def test_the_turnout_chord_is_measured_from_the_main_wire_at_the_crossing():
    study = load_switch_study(STUDY)
    line = study.line
    assert line.on_catenary and line.crossing_x == 330.0 and study.end > line.crossing_x > study.start
    assert line.turnout_at(line.crossing) == pytest.approx((line.landing_height, 0.0))
    # from the right in plan at 5 deg, out beyond the horn tips at both anchors
    half = study.pantograph.horn_profile.bow_width / 2
    assert line.turnout_at(0.0)[1] > half and line.turnout_at(line.line_length)[1] < -half
    assert math.degrees(math.atan(line.turnout_at(line.crossing - 1.0)[1])) == pytest.approx(5.0)


def test_a_crossing_outside_the_main_line_and_a_turnout_wire_without_tension_exit_2_with_file_and_key(tmp_path, capsys):
    def edit(d):
        d["main_wire"]["crossing_at"] = "700 m"       # the EN line is 600 m long
        del d["turnout_wire"]["tension"]
    path = _copy(tmp_path, line_edit=edit)
    with pytest.raises(ConfigError) as e:
        load_switch_study(path)
    where = {(Path(p.file).name, p.path): p.message for p in e.value.problems}
    assert set(where) == {(LINE.name, "main_wire.crossing_at"), (LINE.name, "turnout_wire.tension")}
    assert "outside the main line" in where[(LINE.name, "main_wire.crossing_at")]
    from pantocat.cli import main
    assert main(["switch", str(path), "--out", str(tmp_path / "out")]) == 2       # in-process: the command's exit code
    err = capsys.readouterr().err
    assert "main_wire.crossing_at" in err and LINE.name in err and "Traceback" not in err


def test_a_multibody_pantograph_on_a_crossing_and_a_map_over_one_are_refused(tmp_path):
    mb = str(ROOT / "models/pantographs/generic-highspeed-multibody.yaml")
    with pytest.raises(ConfigError) as e:
        load_switch_study(_copy(tmp_path, study_edit=lambda d: d.update(pantograph=mb)))
    assert [p.path for p in e.value.problems] == ["pantograph"]
    from pantocat.config.switch import load_switch_map
    m = tmp_path / "map.yaml"
    m.write_text(f"study: switch-map\nswitch: {STUDY.name}\ngrid:\n  horizontal_incidence: [5 deg, 6 deg]\n")
    _copy(tmp_path)
    with pytest.raises(ConfigError) as e:
        load_switch_map(m)
    assert [p.path for p in e.value.problems] == ["switch"]


def test_the_main_catenary_key_is_required_with_model_catenary(tmp_path):
    path = tmp_path / LINE.name
    data = yaml.safe_load(LINE.read_text())
    del data["main_wire"]["catenary"]
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError) as e:
        load_switch_line(path)
    assert "main_wire.catenary" in [p.path for p in e.value.problems]


@pytest.mark.extended
def test_a_short_crossing_pass_lifts_both_wires_and_raises_the_force_in_the_crossing_zone(tmp_path):
    """Three spans of the EN line, the crossing at mid-span of the second (x = 90 m), the turnout
    wire at 15 deg and 60 mm above the main wire there, so that it crosses the bow within 7 m: the
    horn picks it up (a strike at 250 km/h: the horn meets the wire at 19 m/s across), the bow lifts
    it at the crossing, and the main wire rises less there than without it (a stiffer crossing)."""
    from dataclasses import replace

    from pantocat.studies.switch import run_switch

    def line(d):
        d["main_wire"]["crossing_at"] = "90 m"
        d["crossing"]["horizontal_incidence"] = "15 deg"
        d["crossing"]["landing_height"]["value"] = "60 mm"
        d["line_length"], d["crossing"]["position"] = "12 m", "6 m"
    study = load_switch_study(_copy(tmp_path, line_edit=line, catenary_edit=lambda d: d["spans"].update(count=3)))
    s = run_switch(replace(study, start=85.5, end=91.5))
    c = s["crossing"]
    assert "horn" in s["switch"]["first_contact"]["part"]
    assert c["zone_peak_N"] > c["zone_peak_without_turnout_N"] + 100.0
    assert c["turnout_wire_uplift_at_crossing"]["max_mm"] > 5.0
    assert c["main_wire_uplift_at_crossing"]["max_mm"] < c["main_wire_uplift_without_turnout"]["max_mm"]
