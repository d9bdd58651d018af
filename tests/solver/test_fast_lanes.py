"""The fast solver's two-lane solve (a 3D line: heights at the even indices, lateral twins at the
odd ones, ``solver/fast/model3d.py``): the lanes' recurrences against the one-lane solve, the block
Jacobi sweeps against a dense solve of the coupled matrix, the fallback where the coupling is too
strong, and the products on every other diagonal against K q + D v."""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest
from scipy import sparse
from scipy.linalg.lapack import dpbtrf

from pantocat.solver.fast import banded, records
from pantocat.solver.fast.integrator import LaneFactors

N_LANE = 200


def _lane(rng, kd: int = 8) -> np.ndarray:
    """A banded SPD matrix of one lane, diagonally dominant (its inverse decays, as S's does)."""
    A = np.zeros((N_LANE, N_LANE))
    for m in range(1, kd + 1):
        d = rng.uniform(-1, 1, N_LANE - m)
        A += np.diag(d, m) + np.diag(d, -m)
    return A + np.eye(N_LANE) * (2 * kd + 3)


def _two_lanes(rng, coupling: float) -> np.ndarray:
    """Two lanes interleaved (2p, 2p + 1) with cross entries of size ``coupling`` between a few
    pairs of neighbours, as the inclined droppers couple a height and a lateral position."""
    S = np.zeros((2 * N_LANE, 2 * N_LANE))
    S[0::2, 0::2], S[1::2, 1::2] = _lane(rng), _lane(rng)
    for p in range(5, N_LANE - 5, 23):
        for i, j in ((2 * p, 2 * p + 3), (2 * p + 2, 2 * p + 1), (2 * p, 2 * p + 1)):
            S[i, j] = S[j, i] = coupling * rng.uniform(0.5, 1.0)
    return S


def _kernel_lanes(S: np.ndarray, K=None, D=None):
    lf = LaneFactors(sparse.csr_matrix(S))
    zero = sparse.csr_matrix(S.shape)
    model = SimpleNamespace(K=zero if K is None else K, D=zero if D is None else D)
    return lf, records._lanes(SimpleNamespace(lanes=lf), model)


def _band(lanes, S):
    ab = np.zeros((17, S.shape[0]))
    for m in range(17):
        ab[16 - m, m:] = np.diag(S, m)
    factor, info = dpbtrf(ab, lower=0)
    assert info == 0
    return banded.Band(*banded.factor_rows(factor), np.zeros((0, 0)), np.zeros((0, 0)), lanes)


def test_the_two_lane_solve_is_the_one_lane_solve_on_each_lane_to_the_bit():
    rng = np.random.default_rng(1)
    S = _two_lanes(rng, 0.0)
    lf, lanes = _kernel_lanes(S)
    b = rng.normal(size=2 * N_LANE)
    both = b.copy()
    banded._solve8x2(lanes.rows0, lanes.inv2_0, lanes.rows1, lanes.inv2_1, both)
    for lane, (rows, inv2) in enumerate(((lanes.rows0, lanes.inv2_0), (lanes.rows1, lanes.inv2_1))):
        one = b[lane::2].copy()
        banded.band_solve(rows, inv2, one)
        assert np.array_equal(both[lane::2], one)
    np.testing.assert_allclose(S @ both, b, atol=1e-12)
    assert lf.sweeps == 0 and lf.cross.nnz == 0  # nothing between the lanes: nothing to sweep


def test_the_jacobi_sweeps_solve_the_coupled_matrix_to_round_off():
    """A coupling like the EN line's (rho(B^-1 E) ~ 1e-6): one sweep, as the spectral radius asks,
    leaves the error bound rho^2 of the dense solve; the lanes alone miss it by ~rho (the coupling
    matters)."""
    rng = np.random.default_rng(2)
    S = _two_lanes(rng, 2e-5)
    lf, lanes = _kernel_lanes(S)
    B = S.copy()
    B[lf.cross.nonzero()] = 0.0
    exact = np.max(np.abs(np.linalg.eigvals(np.linalg.solve(B, lf.cross.toarray()))))
    assert lf.rho == pytest.approx(exact, rel=0.2) and 1e-8 < exact < 1e-4
    assert lf.sweeps == 1
    b = rng.normal(size=2 * N_LANE)
    x = np.linalg.solve(S, b)
    r, u = np.zeros_like(b), np.zeros_like(b)
    got = b.copy()
    banded.solve(_band(lanes, S), got, r, u)
    scale = np.max(np.abs(x))
    assert np.max(np.abs(got - x)) <= (10 * exact ** 2 + 1e-14) * scale
    twice = b.copy()  # a second sweep: round-off
    banded.lane_solve(lanes._replace(sweeps=2), twice, r, u)
    assert np.max(np.abs(twice - x)) <= 1e-14 * scale
    apart = b.copy()
    banded.lane_solve(lanes._replace(sweeps=0), apart, r, u)
    assert np.max(np.abs(apart - x)) > 0.01 * exact * scale


def test_a_strong_coupling_is_solved_by_the_whole_factor():
    rng = np.random.default_rng(3)
    S = _two_lanes(rng, 2.0)
    lf, lanes = _kernel_lanes(S)
    assert lf.rho > 1e-3 and lf.sweeps == -1
    b = rng.normal(size=2 * N_LANE)
    got = b.copy()
    banded.solve(_band(lanes, S), got, np.zeros_like(b), np.zeros_like(b))
    np.testing.assert_allclose(got, np.linalg.solve(S, b), rtol=1e-12, atol=1e-14)


def test_the_products_on_every_other_diagonal_are_k_q_plus_d_v():
    rng = np.random.default_rng(4)
    K, D = _two_lanes(rng, 3.0), _two_lanes(rng, 0.5)
    D[0, 7] = D[7, 0] = 0.25  # an entry between the lanes in D alone
    _, lanes = _kernel_lanes(K + np.eye(2 * N_LANE) * 100, sparse.csr_matrix(K), sparse.csr_matrix(D))
    q, v = rng.normal(size=2 * N_LANE), rng.normal(size=2 * N_LANE)
    pad = np.zeros(banded.LANE_PAD)
    y = np.ones(2 * N_LANE)
    band = banded.Band(np.zeros((0, 9)), np.zeros(0), np.zeros((0, 0)), np.zeros((0, 0)), lanes)
    banded.products(band, np.concatenate([pad, q, pad]), np.concatenate([pad, v, pad]), y)
    np.testing.assert_allclose(y, 1.0 + K @ q + D @ v, rtol=1e-12, atol=1e-11)
