"""Bad defects in a catenary file: exit 2 with the file and the key, no traceback, nothing written."""
import pytest
import yaml

from tests.cli.test_cli_errors import run_cli
from tests.conftest import MODELS

ASSUMED = {"provenance": "assumed", "source": "test"}
GOOD = [{"type": "point_mass", "position": "313.75 m", "mass": {"value": "5 kg", **ASSUMED}},
        {"type": "dropper_missing", "span": 6, "dropper": 5}]


@pytest.mark.parametrize("bad, message", [
    ({"type": "point_mass", "position": "613.75 m", "mass": {"value": "5 kg", **ASSUMED}},
     "bad.yaml: defects[2].position: 613.75 m lies outside the line (0, 600) m"),
    ({"type": "dropper_length", "span": 6, "dropper": 10, "error": {"value": "-20 mm", **ASSUMED}},
     "bad.yaml: defects[2].dropper: span 6 has 9 droppers (numbered from 1), got 10"),
    ({"type": "dropper_missing", "span": 11, "dropper": 1},
     "bad.yaml: defects[2].span: the line has 10 spans (numbered from 1), got 11"),
    ({"type": "wear", "start": "300 m", "end": "310 m", "remaining_section": {"value": 0, **ASSUMED}},
     "bad.yaml: defects[2].remaining_section.value: must be > 0, got 0"),
    ({"type": "wear", "start": "300 m", "end": "290 m", "remaining_section": {"value": 0.8, **ASSUMED}},
     "bad.yaml: defects[2].end: must lie after start (300 m), got 290 m"),
    ({"type": "point_mass", "position": "313.75 m", "mass": "5 kg"},
     "bad.yaml: defects[2].mass: a physical parameter needs a value and its provenance"),
])
def test_bad_defect_refused_with_file_and_key(tmp_path, bad, message):
    d = yaml.safe_load((MODELS / "catenaries" / "en50318-2002.yaml").read_text())
    d["defects"] = [*GOOD, bad]
    (tmp_path / "bad.yaml").write_text(yaml.safe_dump(d))
    r = run_cli("static", "bad.yaml", "--out", str(tmp_path / "o"), cwd=tmp_path)
    assert r.returncode == 2
    assert message in r.stderr, r.stderr
    assert "Traceback" not in r.stderr
    assert not (tmp_path / "o").exists()
