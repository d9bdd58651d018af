"""The multibody model file: the generic pantograph loads, bad files are refused with key paths."""
import copy

import pytest
import yaml

from pantocat.config.multibody import read_multibody
from pantocat.config.pantograph import load_pantograph
from pantocat.errors import ConfigError

from tests.conftest import MODELS

MB_FILE = MODELS / "pantographs" / "generic-highspeed-multibody.yaml"


@pytest.fixture(scope="module")
def mb_data() -> dict:
    return yaml.safe_load(MB_FILE.read_text(encoding="utf-8"))


@pytest.fixture
def mb_copy(mb_data) -> dict:
    return copy.deepcopy(mb_data)


def _problems(data) -> list[str]:
    with pytest.raises(ConfigError) as exc:
        read_multibody(data, "bad.yaml")
    return [str(p) for p in exc.value.problems]


def test_generic_model_loads_with_two_strips_and_provenance():
    m = load_pantograph(MB_FILE)
    assert m.type == "multibody"
    assert [s.name for s in m.strips] == ["front", "rear"]
    assert [round(s.x_offset, 6) for s in m.strips] == [0.25, -0.25]
    assert {b.name for b in m.bodies} == {"lower_arm", "upper_arm", "lower_rod", "upper_rod", "bow"}
    assert m.body("lower_arm").mass == pytest.approx(14.0)
    assert m.actuation.nominal_pressure == pytest.approx(3.5e5)
    assert m.control.setpoint(0.0) == pytest.approx(3.5e5)
    # every physical parameter carries a label; this model is all assumed
    assert m.provenance and {p.label for p in m.provenance.values()} <= {"assumed", "secondary"}
    assert m.provenance["head.horn_tube.contact.friction"].label == "secondary"  # the one value from a handbook
    assert "bodies[0].mass" in m.provenance


def test_unknown_key_named_with_its_path(mb_copy):
    mb_copy["bodies"][0]["colour"] = "red"
    probs = _problems(mb_copy)
    assert any(p.startswith("bad.yaml: bodies[0].colour: unknown key") for p in probs), probs


def test_negative_mass_refused(mb_copy):
    mb_copy["bodies"][1]["mass"]["value"] = "-8 kg"
    probs = _problems(mb_copy)
    assert any("bodies[1].mass.value: must be > 0" in p for p in probs), probs


def test_joint_naming_missing_body(mb_copy):
    mb_copy["joints"][2]["bodies"] = ["lower_arm", "upper_armm"]
    probs = _problems(mb_copy)
    assert any("joints[2].bodies[1]: body 'upper_armm' does not exist" in p for p in probs), probs


def test_wrong_unit_and_missing_key_reported_together(mb_copy):
    mb_copy["head"]["strips"][0]["suspension"]["stiffness"]["value"] = "3500 N"
    del mb_copy["actuation"]["piston_area"]
    probs = _problems(mb_copy)
    assert any("head.strips[0].suspension.stiffness.value" in p and "wrong unit" in p for p in probs), probs
    assert any("actuation.piston_area: missing required key" in p for p in probs), probs


def test_linkage_must_have_one_degree_of_freedom(mb_copy):
    mb_copy["joints"].pop()   # drop a bushing: the bow can rock
    probs = _problems(mb_copy)
    assert any("joints: the linkage must have one degree of freedom" in p for p in probs), probs


def test_undefined_point_refused(mb_copy):
    mb_copy["joints"][0]["point"] = "Z"
    probs = _problems(mb_copy)
    assert any("joints[0].point: point 'Z' is not defined" in p for p in probs), probs
