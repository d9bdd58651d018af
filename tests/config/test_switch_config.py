"""Switch files: the turnout wire's geometry from the crossing and its incidence, and bad input
named by file and key."""
import math
from pathlib import Path

import pytest
import yaml

from pantocat.config.switch import load_switch_line, load_switch_study
from pantocat.errors import ConfigError

ROOT = Path(__file__).resolve().parents[2]
LINE = ROOT / "models/catenaries/switch/turnout-7.5deg.yaml"
STUDY = ROOT / "studies/switch-30kmh.yaml"
PANTOGRAPH = ROOT / "models/pantographs/en50318-2mass.yaml"


def test_turnout_chord_passes_the_crossing_at_the_landing_height_with_its_incidence():
    line = load_switch_line(LINE)
    assert line.turnout_at(line.crossing) == pytest.approx((0.20, -0.31))
    (y0, z0), (y1, z1) = line.turnout_at(line.crossing - 1.0), line.turnout_at(line.crossing)
    assert math.degrees(math.atan((z0 - z1) / 1.0)) == pytest.approx(7.5)           # from the right, in plan
    run = math.hypot(1.0, z0 - z1)
    assert math.degrees(math.atan((y1 - y0) / run)) == pytest.approx(2.0)           # rising to the crossing
    mirror = line.mirrored()
    assert mirror.turnout_at(10.0) == pytest.approx((line.turnout_at(10.0)[0], -line.turnout_at(10.0)[1]))


def _broken(tmp_path, edit, source=LINE):
    data = yaml.safe_load(source.read_text())
    edit(data)
    out = tmp_path / source.name
    out.write_text(yaml.safe_dump(data))
    return out


@pytest.mark.parametrize("key, value", [("horizontal_incidence", "0 deg"), ("horizontal_incidence", "90 deg"),
                                        ("vertical_incidence", "0 deg"), ("vertical_incidence", "95 deg")])
def test_an_incidence_of_0_or_90_deg_and_more_is_refused(tmp_path, key, value):
    path = _broken(tmp_path, lambda d: d["crossing"].__setitem__(key, value))
    with pytest.raises(ConfigError) as e:
        load_switch_line(path)
    (p,) = e.value.problems
    assert p.file == str(path) and p.path == f"crossing.{key}" and "between 0 and 90 deg" in p.message


def test_a_crossing_outside_the_line_and_a_turnout_wire_without_tension_are_refused(tmp_path):
    def edit(d):
        d["crossing"]["position"] = "30 m"
        del d["turnout_wire"]["tension"]
    with pytest.raises(ConfigError) as e:
        load_switch_line(_broken(tmp_path, edit))
    where = {p.path: p.message for p in e.value.problems}
    assert set(where) == {"crossing.position", "turnout_wire.tension"}
    assert "outside the line" in where["crossing.position"]


def test_a_switch_study_refuses_a_horn_without_tube_radius(tmp_path):
    pan = _broken(tmp_path, lambda d: d["horns"].pop("tube_radius"), PANTOGRAPH)
    line = tmp_path / LINE.name
    line.write_text(LINE.read_text())
    study = _broken(tmp_path, lambda d: d.update(catenary=line.name, pantograph=pan.name), STUDY)
    with pytest.raises(ConfigError) as e:
        load_switch_study(study)
    (p,) = e.value.problems
    assert p.file == str(pan) and p.path == "horns.tube_radius"


def test_a_horn_softer_than_the_strip_is_refused(tmp_path):
    line = tmp_path / LINE.name
    line.write_text(LINE.read_text())
    pan = tmp_path / PANTOGRAPH.name
    pan.write_text(PANTOGRAPH.read_text())
    study = _broken(tmp_path, lambda d: d.update(catenary=line.name, pantograph=pan.name) or
                    d["strip_contact"].__setitem__("stiffness", {"value": "1e6 N/m", "provenance": "assumed"}), STUDY)
    with pytest.raises(ConfigError) as e:
        load_switch_study(study)
    assert [p.path for p in e.value.problems] == ["horns.contact.stiffness"]


def test_shipped_switch_files_load_with_provenance():
    files = sorted((ROOT / "models/catenaries/switch").glob("*.yaml"))
    assert files
    for f in files:
        line = load_switch_line(f)
        assert line.turnout_wire.tension > 0 and 0 < line.crossing < line.line_length
        assert all(p.label in ("published", "secondary", "assumed") for p in line.provenance.values())
        assert "turnout_wire.tension" in line.provenance and "crossing.landing_height" in line.provenance
