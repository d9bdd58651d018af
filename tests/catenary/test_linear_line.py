"""The line linearised about its static state (catenary/linear_line.py), planar and 3D: the static
state is its equilibrium, the planar line is the fast solver's model, a 3D line without stagger
has the planar line's vertical spectrum, a tensioned wire bends laterally as the closed forms say,
and point forces deflect it as the non-linear ANCF statics do."""
from dataclasses import replace

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np
import pytest
from scipy.linalg import eigh
from scipy.sparse.linalg import eigsh, splu

from pantocat.catenary.cable3d import SPATIAL
from pantocat.catenary.linear_line import linear_line
from pantocat.catenary.linearised import wire_tangent
from pantocat.catenary.statics import find_static_equilibrium, solve_static, static_settings
from pantocat.catenary.statics3d import find_static_equilibrium_3d
from pantocat.config.catenary import LateralLayout, load_catenary
from tests.conftest import MODELS

EN = MODELS / "catenaries" / "en50318-2002.yaml"


def en_line(cw=None, mw=None):
    """The EN 50318 line (10 spans of 60 m), its stagger (+-0.2 m) or the one given per support."""
    m = load_catenary(EN)
    cw = m.lateral.contact_wire if cw is None else tuple(cw)
    return replace(m, lateral=LateralLayout(cw, cw if mw is None else tuple(mw), True))


ZERO = (0.0,) * 11


@pytest.fixture(scope="module")
def planar():
    static = find_static_equilibrium(en_line(ZERO))
    return static, linear_line(static)


@pytest.fixture(scope="module")
def staggered():
    static = find_static_equilibrium_3d(en_line())
    return static, linear_line(static)


def spectrum(line, k: int):
    """Lowest k eigenfrequencies (Hz) of the undamped line and each mode's share of kinetic energy
    in the vertical coordinates."""
    w, v = eigsh(line.stiffness.tocsc(), k=k, M=line.mass.tocsc(), sigma=0, which="LM")
    order = np.argsort(w)
    w, v = w[order], v[:, order]
    vertical = np.zeros(line.size, bool)
    for wire in ("contact_wire", "messenger_wire"):
        for c in line.cable.vertical:
            vertical[line.dofs(wire, np.arange(len(getattr(line, wire).nodes)), c)] = True
    mv = line.mass @ v
    share = np.sum((v * mv)[vertical], axis=0) / np.sum(v * mv, axis=0)
    return np.sqrt(w) / (2 * np.pi), share


# -- the static state ------------------------------------------------------------------------------
@pytest.mark.parametrize("which", ["planar", "staggered"])
def test_static_state_is_an_equilibrium_of_the_linear_line(which, request):
    """K q_s - f: f is assembled from gravity, preloads, the ANCF internal force and the droppers'
    static forces, so this is what those forces leave unbalanced (a node's weight is ~6.6 N)."""
    static, line = request.getfixturevalue(which)
    r = line.static_residual()
    print(f"\n{which}: max |K q_s - f| = {np.max(np.abs(r)):.2e} N")
    assert np.max(np.abs(r)) < 1e-3
    # and the droppers' law gives their ANCF static force at q_s
    d = line.droppers
    np.testing.assert_allclose(d.stiffness * d.stretch(line.q_static), d.static_force, rtol=1e-9)
    assert np.min(d.static_force) > 50.0


def test_planar_line_is_the_fast_solvers_model(planar):
    """On the planar statics the line's M, D, K are the ones the fast solver assembles itself."""
    from pantocat.config.simulation import load_simulation
    from pantocat.solver.fast import LinearModel
    from tests.conftest import STUDIES

    static, line = planar
    cfg = load_simulation(STUDIES / "en50318-300kmh-fast.yaml")
    fast = LinearModel(replace(cfg, catenary=static.model), static, chains=False)
    for mine, theirs in ((line.stiffness, fast.K), (line.mass, fast.M), (line.damping, fast.D)):
        natural = theirs[fast.new][:, fast.new]
        assert abs(mine - natural).max() <= 1e-12 * abs(natural).max()


# -- spectra ---------------------------------------------------------------------------------------
def test_zero_stagger_3d_line_has_the_planar_vertical_spectrum(planar):
    """Without stagger the 3D line's vertical modes are the planar line's (first 30, 1e-6) and its
    other modes are purely lateral."""
    static3 = find_static_equilibrium_3d(en_line(ZERO))
    f2, _ = spectrum(planar[1], 30)
    f3, share = spectrum(linear_line(static3), 90)
    assert np.all((share > 1 - 1e-9) | (share < 1e-9))  # uncoupled
    vertical = f3[share > 0.5]
    assert len(vertical) >= 30
    print("\nzero stagger: max relative difference", np.max(np.abs(vertical[:30] / f2 - 1)))
    np.testing.assert_allclose(vertical[:30], f2, rtol=1e-6)


def test_stagger_lowers_the_vertical_frequencies_by_the_along_track_share_of_the_tension(planar, staggered):
    """With +-0.2 m stagger on 60 m spans the wires run at atan(0.4 / 60) in plan view: the along-track
    tension H = T cos(angle) and the vertical frequencies (~ sqrt(H)) fall by ~1.1e-5."""
    f2, _ = spectrum(planar[1], 30)
    f3, share = spectrum(staggered[1], 90)
    vertical = f3[share > 0.5][:30]
    diff = vertical / f2 - 1
    expected = np.sqrt(np.cos(np.arctan(0.4 / 60.0))) - 1
    print(f"\nstagger: vertical frequency change {diff.min():.3e} .. {diff.max():.3e} (H share: {expected:.3e})")
    assert np.all(np.abs(diff - expected) < 0.2 * abs(expected))
