"""Equivalent 3-mass identification from the multibody FRF, through the CLI-facing command."""
import csv

import numpy as np
import pytest

from pantocat.config.pantograph import LumpedPantograph, load_pantograph
from pantocat.studies.frf import frf_lumped
from pantocat.studies.impedance import frf_command
from tests.conftest import MODELS

MB_FILE = MODELS / "pantographs" / "generic-highspeed-multibody.yaml"


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("frf")
    return out, frf_command(str(MB_FILE), str(out), identify=True)


@pytest.mark.extended
def test_command_writes_its_files(run):
    out, summary = run
    assert {p.name for p in out.iterdir()} == {"frf.csv", "frf.png", "equivalent-3mass.yaml"}
    assert summary["points"] == 40 and summary["frequencies_Hz"] == [0.5, 20.0]
    print(f"3-mass fit error {summary['fit_error_percent']:.2f} %: {summary['equivalent']}")


@pytest.mark.extended
def test_identified_yaml_loads_with_provenance(run):
    out, summary = run
    m = load_pantograph(out / "equivalent-3mass.yaml")
    assert isinstance(m, LumpedPantograph) and [x.name for x in m.masses] == ["head", "frame", "base"]
    assert {p.label for p in m.provenance.values()} == {"assumed"}
    src = m.provenance["masses[0].mass"].source
    assert src.startswith("identified from generic-highspeed-multibody.yaml FRF, fit error")
    assert [s.name for s in m.strips] == ["front", "rear"]


@pytest.mark.extended
def test_identified_model_matches_multibody_within_ten_percent(run):
    # recompute the error from the written files, not from the optimiser's own number
    out, summary = run
    with open(out / "frf.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    f = np.array([float(r["frequency_Hz"]) for r in rows])
    k_mb = np.array([float(r["K_abs_N_per_m"]) for r in rows])
    k_eq = np.abs(frf_lumped(load_pantograph(out / "equivalent-3mass.yaml"), f).dynamic_stiffness)
    err = np.max(np.abs(k_eq / k_mb - 1.0)) * 100
    print(f"max |K| error of the written 3-mass model over {f[0]}-{f[-1]} Hz: {err:.2f} %")
    assert err < 10.0
    assert err == pytest.approx(summary["fit_error_percent"], abs=0.1)  # YAML rounding only


def test_command_on_a_lumped_model(tmp_path):
    summary = frf_command(str(MODELS / "pantographs" / "benchmark-3mass.yaml"), str(tmp_path))
    assert "equivalent_yaml" not in summary
    assert {p.name for p in tmp_path.iterdir()} == {"frf.csv", "frf.png"}
