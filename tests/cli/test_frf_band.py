"""``pantocat frf --band F_MIN F_MAX --points N``: a bad band stops with exit 2 and writes nothing."""
from tests.cli.test_cli_errors import run_cli


def test_a_reversed_band_is_refused_and_nothing_is_written(tmp_path):
    r = run_cli("frf", "benchmark-3mass", "--band", "40", "0.5", "--out", str(tmp_path / "o"), cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    assert "--band/--points" in r.stderr and "0 < F_MIN < F_MAX" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "o").exists()


def test_a_band_of_a_lumped_model_gives_that_many_points(tmp_path):
    r = run_cli("frf", "benchmark-3mass", "--band", "0.5", "40", "--points", "7", "--out", str(tmp_path / "o"),
                cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    rows = (tmp_path / "o" / "frf.csv").read_text().strip().splitlines()
    assert len(rows) == 8 and rows[1].startswith("0.5,") and rows[-1].startswith("40")
