"""The fast solver's compiled step (solver/fast/step.py) against a numpy stepper of the same algorithm
written apart (tests/solver/fast_reference.py), step by step, and its pieces against the library
routines they replace."""
from dataclasses import replace

import numpy as np
import pytest
from scipy import sparse
from scipy.linalg.lapack import dpbtrf, dpbtrs

from pantocat.catenary.static_cache import cached_static_equilibrium
from pantocat.config.simulation import PantographPlacement, load_simulation
from pantocat.solver.fast import banded, case
from pantocat.solver.scaffold import RunScaffold
from tests.conftest import STUDIES
from tests.solver.fast_reference import reference_run


def _short_line(cfg, spans=3):
    cat = cfg.catenary
    cat = replace(cat, span_lengths=cat.span_lengths[:spans], dropper_positions=cat.dropper_positions[:spans],
                  presag_at_droppers=cat.presag_at_droppers[:spans])
    return replace(cfg, catenary=cat, analysis=replace(cfg.analysis, section=None))


def _both(cfg):
    static = cached_static_equilibrium(cfg.catenary, cfg.solver.element_length, n_probes=1)
    return case.run(cfg, RunScaffold(cfg), static), reference_run(cfg, static)


def _agree(compiled, reference):
    assert compiled.steps == reference.steps and compiled.newton_iterations == reference.newton_iterations
    for a, b in zip(compiled.strips, reference.strips):
        scale = np.max(np.abs(b.force))
        assert scale > 50.0  # the strips press on the wire
        assert np.max(np.abs(a.force - b.force)) < 1e-9 * scale
        assert np.max(np.abs(a.height - b.height)) < 1e-12
    assert np.max(np.abs(compiled.support_uplift - reference.support_uplift)) < 1e-12


def test_the_compiled_step_reproduces_the_numpy_step_within_round_off():
    """EN 50318 at 300 km/h over 60 m on 3 spans: droppers go slack, the strip crosses a support."""
    cfg = _short_line(load_simulation(STUDIES / "en50318-300kmh-fast.yaml"))
    compiled, reference = _both(replace(cfg, distance=60.0))
    _agree(compiled, reference)


@pytest.mark.extended
def test_two_pantographs_with_bump_stops_agree_too():
    """Several contacts (a dense small Woodbury system) and the chain's bump stops, which engage."""
    cfg = _short_line(load_simulation(STUDIES / "en50318-300kmh-fast.yaml"), spans=4)
    model = cfg.pantographs[0].model
    head = replace(model.masses[0], stop_up=0.004, stop_down=0.004, stop_stiffness=5e4)
    model = replace(model, masses=(head,) + tuple(model.masses[1:]))
    cfg = replace(cfg, distance=50.0, pantographs=(PantographPlacement("leading", model, 70.0),
                                                   PantographPlacement("trailing", model, 10.0)))
    compiled, reference = _both(cfg)
    _agree(compiled, reference)
    head_travel = compiled.strips[0].height - compiled.strips[0].height[0]
    assert np.ptp(head_travel) > 0.008  # beyond the free stroke: the stops act


@pytest.mark.parametrize("kd", [3, 8, 11])  # padded to the register-window solve, that one, the general one
def test_the_banded_solve_and_products_match_lapack_and_scipy(kd):
    rng = np.random.default_rng(2)
    n = 1200
    A = np.zeros((n, n))
    for m in range(kd + 1):
        d = rng.uniform(-1, 1, n - m)
        A += np.diag(d, m) + (np.diag(d, -m) if m else 0)
    A += np.eye(n) * (4 * kd + 4)  # diagonally dominant: positive definite, its inverse decays
    ab = np.zeros((kd + 1, n))
    for m in range(kd + 1):
        ab[kd - m, m:] = np.diag(A, m)
    factor, info = dpbtrf(ab, lower=0)
    assert info == 0
    b = rng.normal(size=n)
    x = b.copy()
    fact_rows = banded.factor_rows(factor)
    banded.band_solve(*fact_rows, x)
    assert np.allclose(x, dpbtrs(factor, b, lower=0)[0], rtol=1e-12, atol=1e-14)
    assert np.allclose(A @ x, b, atol=1e-12)
    for j0, j1 in ((0, 0), (600, 600), (570, 577), (n - 1, n - 1)):  # a column, a dropper's pair, the ends
        e = np.zeros(n)
        e[j0], e[j1] = 1.0, -1.0 if j1 != j0 else 1.0
        full, part = e.copy(), e.copy()
        banded.band_solve(*banded.factor_rows(factor), full)
        lo, hi = banded.column_solve(*fact_rows, part, j0, j1)
        assert lo <= j0 and hi > j1 and hi - lo < n // 2  # the inverse of this matrix decays: a window
        assert np.all(part[:lo] == 0) and np.all(part[hi:] == 0)
        assert np.max(np.abs(part - full)) <= 1e-15 * np.max(np.abs(full))  # round-off: the cut-off tail is far below it
    D = sparse.random(n, n, density=0.02, random_state=3) + sparse.eye(n)
    D = sparse.csr_matrix(D.toarray() * (np.abs(np.subtract.outer(np.arange(n), np.arange(n))) <= kd))
    v = rng.normal(size=n)
    pad = np.zeros(kd)
    y = np.ones(n)
    banded.band_products(banded.band_rows(sparse.csr_matrix(A), kd), banded.band_rows(D, kd),
                              np.concatenate([pad, x, pad]), np.concatenate([pad, v, pad]), y)
    assert np.allclose(y, 1.0 + b + D @ v, atol=1e-12)


@pytest.mark.parametrize("kd", [3, 8])
def test_the_half_band_products_match_scipy(kd):
    """K and D from their upper triangles' diagonals (the lower read by symmetry), narrow bands padded."""
    rng = np.random.default_rng(4)
    n = 700
    mats = []
    for _ in range(2):
        U = sparse.random(n, n, density=0.3, random_state=rng, format="csr")
        U = sparse.triu(U) - sparse.triu(U, kd + 1)
        mats.append(sparse.csr_matrix(U + sparse.triu(U, 1).T))
    K, D = mats
    G = banded.half_band(K, D)
    pad = np.zeros(banded.KD_FIXED)
    q, v = rng.normal(size=n), rng.normal(size=n)
    y = np.ones(n)
    banded.sym_products8(G, np.concatenate([pad, q, pad]), np.concatenate([pad, v, pad]), y)
    assert np.max(np.abs(y - (1.0 + K @ q + D @ v))) < 1e-12 * np.max(np.abs(K @ q + D @ v))
    with pytest.raises(ValueError, match="half-bandwidth 9"):
        banded.half_band(K + sparse.eye(n, k=9), D)
