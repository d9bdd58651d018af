"""``pantocat frf --min-frequency/--max-frequency/--points``: the band asked is the band computed
(bad values: tests/cli/test_cli_errors.py)."""
from tests.conftest import run_cli


def test_a_band_of_a_lumped_model_gives_that_many_points(tmp_path):
    r = run_cli("frf", "benchmark-3mass", "--min-frequency", "0.5 Hz", "--max-frequency", "40 Hz", "--points", "7",
                "--out", str(tmp_path / "o"), cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    rows = (tmp_path / "o" / "frf.csv").read_text().strip().splitlines()
    assert len(rows) == 8 and rows[1].startswith("0.5,") and rows[-1].startswith("40")
