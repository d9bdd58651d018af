"""The fast solver in 3D: its compiled spellings of the head surface, the pantograph's centre line
and the inclined tension-only dropper bound to the Python laws on the same inputs, and the 3D fast
run against the monolithic 3D ANCF run of the EN 50318 line on a short stretch."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from pantocat import laws
from pantocat.config.simulation import load_simulation
from pantocat.config.three_d import LateralInput
from pantocat.pantograph.head3d import HeadProfile
from pantocat.solver.fast import elements, records

ROOT = Path(__file__).resolve().parents[2]
PROFILES = [HeadProfile(1.1, 0.0, 1.95, 0.2), HeadProfile(1.0, 0.012, 1.9, 0.15), HeadProfile(1.2, 0.01),
            HeadProfile(1.1)]


@pytest.mark.parametrize("profile", PROFILES, ids=["horns", "crowned-horns", "crowned", "flat"])
def test_compiled_head_surface_is_head_profile(profile):
    head = np.array(records._head(profile))
    half, tip = profile.length / 2, profile.half_width
    us = np.concatenate([np.linspace(-1.2, 1.2, 241), [half, -half, tip, -tip, 0.0, half + 1e-9, tip + 1e-9]])
    for u in us:
        assert elements.head_surface(head, u) == profile.surface(float(u)), u


@pytest.mark.parametrize("lateral", [LateralInput(), LateralInput(0.1), LateralInput(-0.05, 0.04, 0.7)])
def test_compiled_centre_line_is_lateral_input(lateral):
    row = np.array(records._centre(lateral))
    for t in np.linspace(0.0, 3.0, 31):
        z, rate = elements.centre_line(row, t)
        assert z == pytest.approx(lateral.at(t), rel=1e-15, abs=1e-15)
        assert rate == pytest.approx(lateral.rate(t), rel=1e-14, abs=1e-15)


def test_compiled_inclined_dropper_is_tension_only_along_its_direction():
    """elements._droppers on two droppers in two fields: the stretch sum n (q_top - q_bot) - u0,
    slack where it is <= 0, and there the taut force k u + c u' taken out along n (top +, bottom -)."""
    n = np.array([[0.96, 0.28], [1.0, 0.0]])
    top, bottom = np.array([[0, 1], [4, 5]]), np.array([[2, 3], [6, 7]])
    k, c, u0 = np.array([2e5, 1e5]), np.array([10.0, 0.0]), np.array([0.01, -0.02])
    dr = records.Droppers(top, bottom, k, c, u0, n)
    rng = np.random.default_rng(3)
    q, v, x = rng.normal(0, 1e-3, 8), rng.normal(0, 0.1, 8), rng.normal(0, 1.0, 8)
    q[0], q[6] = 0.05, 0.05  # the inclined one stretched (taut), the other compressed (slack)
    p = records.Params(1e-3, *laws.alpha_coefficients(1e-3, *laws.generalized_alpha(0.5)), 1e-6, 5e4, 1.0, 0.0)
    out, slack = np.zeros(8), np.zeros(2, dtype=np.bool_)
    elements._droppers(p, q, v, x, dr, slack, out)
    qn, vn = q + p.bq * x, v + p.gv * x
    expected = np.zeros(8)
    for d in range(2):
        u = n[d] @ (qn[top[d]] - qn[bottom[d]]) - u0[d]
        rate = n[d] @ (vn[top[d]] - vn[bottom[d]])
        assert slack[d] == (u <= 0.0)
        taken = k[d] * u + c[d] * rate - laws.tension_only(k[d], c[d], u, rate)
        expected[top[d]] += taken * n[d]
        expected[bottom[d]] -= taken * n[d]
    np.testing.assert_allclose(out, expected, rtol=1e-13, atol=1e-12)
    assert list(slack) == [False, True] and np.any(out != 0.0)  # both branches exercised


def _short(path: str, distance: float, offset: float):
    cfg = load_simulation(ROOT / "studies" / path)
    placements = [replace(p, lateral=LateralInput(offset)) for p in cfg.pantographs]
    return replace(cfg, distance=distance, pantographs=placements, output=replace(cfg.output, solution_file=False))


@pytest.mark.extended
@pytest.mark.parametrize("offset", [0.0, 0.66], ids=["centred", "on-the-horn"])
def test_fast3d_matches_monolithic_3d_on_a_short_stretch(offset):
    """30 m of the EN line at 300 km/h with +-0.2 m stagger: contact force statistics, the lateral
    contact position, zone and horn force of the 3D fast solver against the 3D ANCF monolithic run,
    the pantograph centred and 0.66 m off centre (the wire then runs on the horn 88 % of the time).
    Tolerances: the figures asked of the full line (mean 1 %, sigma 3 %, extremes 5 %, lateral
    5 mm), which the full centred run meets with margin (docs/modelling.md, 3D on the fast solver)."""
    from pantocat.solver.registry import simulate

    fast = simulate(_short("en50318-300kmh-3d-fast.yaml", 30.0, offset))
    mono = simulate(_short("en50318-300kmh-3d.yaml", 30.0, offset))
    assert fast.info["dimensions"] == 3
    f, m = fast.strips[0], mono.strips[0]
    assert len(f.force) == len(m.force)
    assert f.force.mean() == pytest.approx(m.force.mean(), rel=0.01)
    assert f.force.std() == pytest.approx(m.force.std(), rel=0.03)
    assert f.force.max() == pytest.approx(m.force.max(), rel=0.05)
    assert f.force.min() == pytest.approx(m.force.min(), rel=0.05)
    assert np.max(np.abs(f.lateral - m.lateral)) < 5e-3
    assert np.ptp(m.lateral) > 0.05  # the stagger moves the contact across the head: the check has teeth
    assert np.array_equal(f.zone, m.zone)
    horn = np.max(np.abs(m.lateral_force))
    assert np.max(np.abs(f.lateral_force)) == pytest.approx(horn, rel=0.05, abs=1e-9)
    assert (horn > 10.0) == (offset > 0.5)  # on the horn the head pushes the wire sideways


def test_banded_cholesky_is_lapack_dpbtrf():
    """The wide-band factor (3D) against LAPACK's on a banded SPD matrix, and its refusal, at the
    same column, of one that is not positive definite."""
    from scipy.linalg.lapack import dpbtrf

    from pantocat.solver.fast.integrator import banded_cholesky

    rng = np.random.default_rng(5)
    kd, N = 12, 300
    ab = rng.normal(size=(kd + 1, N)) * 0.1
    ab[kd] = 5.0 + rng.random(N)
    for r in range(kd):  # the storage's unused top-left corner: zero, as the fast solver fills it
        ab[r, :kd - r] = 0.0
    expected, info = dpbtrf(ab, lower=0)
    got = ab.copy()
    assert info == 0 and banded_cholesky(got) == 0
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-14)
    bad = ab.copy()
    bad[kd, 40] = -1.0
    assert banded_cholesky(bad.copy()) == dpbtrf(bad, lower=0)[1] == 41
