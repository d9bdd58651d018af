"""`pantocat static` end to end on the EN 50318 line: table, static.json keys, pictures."""
import json

from tests.conftest import run_cli
from tests.conftest import MODELS


def test_static_command_writes_report_and_pictures(tmp_path):
    out = tmp_path / "static"
    r = run_cli("static", str(MODELS / "catenaries" / "en50318-2002.yaml"), "--out", str(out), cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "max CW height error at droppers" in r.stdout
    d = json.loads((out / "static.json").read_text())
    for key in ("dropper_lengths_m", "cw_height_at_droppers_m", "design_height_at_droppers_m", "max_height_error_mm",
                "dropper_forces_N", "elasticity_mm_per_N", "elasticity_nonuniformity"):
        assert key in d
    assert len(d["dropper_lengths_m"]) == 10 and len(d["dropper_lengths_m"][0]) == 9
    assert d["max_height_error_mm"] < 1.0
    e = [p["value"] for p in d["elasticity_mm_per_N"]]
    assert all(0.05 < v < 2.0 for v in e)  # mm/N: a catenary, neither rigid nor slack
    assert max(e) > min(e) and 0 < d["elasticity_nonuniformity"] < 1
    assert (out / "static_geometry.png").stat().st_size > 10_000 and (out / "elasticity.png").stat().st_size > 10_000
