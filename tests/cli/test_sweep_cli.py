"""`pantocat sweep --statistics-only`: every case writes its summary only."""
import json

from pantocat.cli import main
from tests.conftest import STUDIES, write_yaml


def test_a_statistics_only_sweep_writes_only_each_cases_summary(tmp_path):
    f = write_yaml(tmp_path / "sweep.yaml", f"name: one speed\nsimulation: {STUDIES / 'en50318-300kmh-fast.yaml'}\n"
                                            "sweep: {speed: [250 km/h]}\n")
    assert main(["sweep", str(f), "--statistics-only", "--workers", "0", "--out", str(tmp_path / "out")]) in (0, None)
    result = json.loads((tmp_path / "out" / "sweep.json").read_text())
    (case,) = result["cases"]
    assert case["pantographs"][0]["mean_N"] > 50
    assert sorted(p.name for p in (tmp_path / "out" / case["folder"]).iterdir()) == ["resolved_config.json",
                                                                                       "summary.json"]
