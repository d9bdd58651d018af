"""FRF at the strips: analytic lumped chain, the time-domain harness against it, and the
multibody pantograph's physics at the ends of the band."""
import numpy as np
import pytest

from pantocat.config.pantograph import load_pantograph
from pantocat.studies.frf import frf, frf_lumped, frf_time_domain, write_frf
from tests.conftest import MODELS

PANTOS = MODELS / "pantographs"


def test_lumped_limits():
    m = load_pantograph(PANTOS / "benchmark-3mass.yaml")
    r = frf_lumped(m, np.array([1e-4, 2000.0]))
    series = 1.0 / sum(1.0 / x.stiffness for x in m.masses)
    assert r.dynamic_stiffness[0].real == pytest.approx(series, rel=1e-3)     # quasi-static: springs in series
    assert abs(r.apparent_mass[1]) == pytest.approx(m.masses[0].mass, rel=0.01)  # fast: the head alone


@pytest.mark.parametrize("name", ["benchmark-3mass", "en50318-2mass"])
def test_time_domain_harness_matches_analytic(name):
    m = load_pantograph(PANTOS / f"{name}.yaml")
    f = np.array([0.5, 2.0, 6.0, 15.0])
    done = []
    td = frf_time_domain(m, f, progress=done.append)
    assert done == list(f)  # progress after each frequency, in order
    an = frf_lumped(m, f)
    ratio = td.dynamic_stiffness / an.dynamic_stiffness
    np.testing.assert_allclose(np.abs(ratio), 1.0, atol=0.02)
    # the benchmark chain has no head/frame damping: some ramp-in transient stays in the fit
    np.testing.assert_allclose(np.degrees(np.angle(ratio)), 0.0, atol=2.0)


@pytest.fixture(scope="module")
def mb_frf():
    m = load_pantograph(PANTOS / "generic-highspeed-multibody.yaml")
    return m, frf(m, np.array([0.5, 1.0, 4.0, 10.0, 20.0]))


def test_multibody_frf_physics(mb_frf):
    m, r = mb_frf
    strips = sum(s.mass for s in m.strip_bodies)
    k_box = sum(s.suspension.stiffness for s in m.strip_bodies)
    w = 2 * np.pi * 20.0
    # at 20 Hz the frame hardly moves: the strips on their spring boxes, M = m - k/w^2
    assert abs(r.apparent_mass[-1]) == pytest.approx(strips - k_box / w ** 2, rel=0.05)
    assert abs(r.responses["knee"][-1]) < 0.05
    # at 0.5 Hz the whole frame follows the strips (constant-force linkage: little stiffness)
    assert 0.2 < abs(r.responses["knee"][0]) < 1.0
    assert 0.5 < abs(r.responses["upper_arm"][0]) < 1.0
    assert abs(r.dynamic_stiffness[0]) < 2000.0
    assert np.all(r.fit_residual[2:] < 0.02)   # harmonic steady state above the frame mode


def test_write_frf(mb_frf, tmp_path):
    _, r = mb_frf
    files = write_frf(r, tmp_path)
    assert [p.name for p in files] == ["frf.csv", "frf.png"]
    rows = (tmp_path / "frf.csv").read_text().splitlines()
    assert rows[0].startswith("frequency_Hz,K_abs_N_per_m,K_phase_deg")
    assert "knee_ratio_abs" in rows[0] and len(rows) == 1 + len(r.frequencies)
    np.testing.assert_allclose(float(rows[-1].split(",")[1]), abs(r.dynamic_stiffness[-1]), rtol=1e-5)
    assert (tmp_path / "frf.png").read_bytes()[:4] == b"\x89PNG"
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temp files left
