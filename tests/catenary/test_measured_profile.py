"""A measured contact-wire profile (CSV: position, height, stagger) fitted by the form-finding: a
profile recorded from a line with known dropper-length errors gives back those droppers."""
from dataclasses import replace

import numpy as np
import pytest
import yaml

from pantocat.catenary.defects import dropper_index
from pantocat.catenary.statics import find_static_equilibrium
from pantocat.config.catenary import Defect, load_catenary, read_catenary
from pantocat.studies.static import measured_dict
from tests.cli.test_cli_errors import run_cli
from tests.conftest import MODELS

EN = MODELS / "catenaries" / "en50318-2002.yaml"
ERRORS = {(5, 7): -0.025, (6, 3): 0.015, (7, 2): 0.010}  # (span, dropper): length error, m


def write_profile(path, x, height, stagger=None):
    stagger = np.zeros_like(x) if stagger is None else stagger
    rows = "\n".join(f"{a:.6f},{b:.6f},{c:.6f}" for a, b, c in zip(x, height, stagger))
    path.write_text("position,height,stagger\n" + rows + "\n")


def measured_line(tmp_path, csv_name="profile.csv"):
    d = yaml.safe_load(EN.read_text())
    d.pop("presag")
    d["measured_profile"] = {"file": csv_name, "provenance": "assumed", "source": "made from a known defective line"}
    return d


def test_profile_of_a_defective_line_is_fitted_to_its_droppers(tmp_path):
    line = load_catenary(EN)
    defective = find_static_equilibrium(replace(line, defects=tuple(
        Defect("dropper_length", span=s, dropper=k, error=e) for (s, k), e in ERRORS.items())))
    x = defective.geometry.node_x
    write_profile(tmp_path / "profile.csv", x, line.contact_wire_height + defective.wire_dy("contact_wire"))
    fitted_model = read_catenary(measured_line(tmp_path), str(tmp_path / "measured.yaml"))
    fitted = find_static_equilibrium(fitted_model)
    report = measured_dict(fitted)["measured_profile"]
    assert report["max_residual_at_droppers_mm"] <= 1.0
    # the fit finds the droppers the line really has: the design's with the errors
    assert np.max(np.abs(fitted.form.dropper_lengths - defective.form.dropper_lengths)) < 1e-3
    design = find_static_equilibrium(line)
    for (s, k), e in ERRORS.items():
        i = dropper_index(line, s, k)
        assert fitted.form.dropper_lengths[i] - design.form.dropper_lengths[i] == pytest.approx(e, abs=1e-3)


@pytest.mark.parametrize("rows, message", [
    ("position,height\n0,5.3\n600,5.3\n", "profile.csv: CSV line 1: missing column(s) stagger"),
    ("position,height,stagger\n0,5.3,0\n300,5.3,0\n200,5.3,0\n600,5.3,0\n",
     "profile.csv: CSV line 4: positions must increase, 200 m after 300 m"),
    ("position,height,stagger\n0,5.3,0\n300,high,0\n", "profile.csv: CSV line 3: expected three numbers"),
])
def test_bad_profile_refused_with_file_key_and_csv_line(tmp_path, rows, message):
    (tmp_path / "profile.csv").write_text(rows)
    (tmp_path / "measured.yaml").write_text(yaml.safe_dump(measured_line(tmp_path)))
    r = run_cli("static", "measured.yaml", "--out", str(tmp_path / "o"), cwd=tmp_path)
    assert r.returncode == 2
    assert "measured.yaml: measured_profile.file: " + message in r.stderr, r.stderr
    assert "Traceback" not in r.stderr
    assert not (tmp_path / "o").exists()
