"""The banded linear algebra of the fast solver's compiled step (numba): the Newton matrix's solves
and the K q* + D v* products.

- S = U^T U by its banded Cholesky factor (LAPACK ``dpbtrf``, upper) written as U = diag(d) (I + V),
  V strictly upper: ``rows[kd + j, m] = V[j, j + m]`` (kd zero rows on top, so the forward pass
  reads V's columns without a negative index), ``inv2[j] = 1 / d_j^2``. A solve is two recurrences
  of one fused multiply-add each per unknown (``factor_rows``); with kd = 8 (the two-wire lines;
  smaller bands are padded to it) the last kd values are kept in registers, since the recurrences
  are latency-bound, not flop-bound;
- K and D (symmetric) by the diagonals of their upper triangles, ``G[m, 8 + i] = K[i, i + m]``,
  ``G[9 + m, 8 + i] = D[i, i + m]`` (``half_band``, half-bandwidth <= 8: 9 diagonals each instead of
  a full band's 17, so the step reads half the bytes, which is its cost once the bands leave the L2
  cache on long lines), multiplied with q*, v* held in arrays padded by 8 zeros at each end (``qp``,
  ``vp``; q*, v* are views into them): all 34 terms of a row in one expression, which LLVM
  vectorises across rows (``sym_products8``). Wider bands: full bands by rows, one dot product per
  row (``band_rows``, ``band_products``);
- S's banded Cholesky factor itself for the wide bands of 3D lines (``banded_cholesky``: LAPACK's
  ``dpbtrf`` is slow there), called from Python by ``integrator.BandedCholesky``.
"""
from __future__ import annotations

from collections import namedtuple

import numpy as np
from numba import njit

KD_FIXED = 8  # the band the register-window solve is written for (two wires: 8)

# the Newton matrix's factor and K, D as the step reads them: ``rows``, ``inv2`` (``factor_rows``),
# and either ``half_band``'s G in ``k_band`` with ``d_band`` empty, or full bands by rows of K and D;
# ``lanes``: a 3D line's two lanes (``Lanes``; planar: empty, ``NO_LANES``)
Band = namedtuple("Band", "rows inv2 k_band d_band lanes")
# the lanes of a model numbered in two (index 2p: lane 0's p-th coordinate, 2p + 1: lane 1's): each
# lane's factor (``factor_rows``, kd <= 8), the entries of S, K and D between the lanes (i, j and
# their values s, k, d; both triangles), the block Jacobi sweeps that take S's up (-1: too strong a
# coupling, the whole factor solves) and ``lane_band``'s G of K and D within the lanes
Lanes = namedtuple("Lanes", "rows0 inv2_0 rows1 inv2_1 i j s k d sweeps g")
NO_LANES = Lanes(np.zeros((0, 9)), np.zeros(0), np.zeros((0, 9)), np.zeros(0), np.zeros(0, np.int64),
                 np.zeros(0, np.int64), np.zeros(0), np.zeros(0), np.zeros(0), 0, np.zeros((0, 0)))
LANE_PAD = 2 * KD_FIXED  # q*, v* padding of a two-lane model (its K and D reach 16 off the diagonal)



def factor_rows(ab: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(rows, inv2) of a LAPACK upper banded Cholesky factor ``ab`` (``dpbtrf``, lower=0); bands
    narrower than ``KD_FIXED`` are padded to it with zeros (same arithmetic on zeros: same result)."""
    kd, N = ab.shape[0] - 1, ab.shape[1]
    w = max(kd, KD_FIXED)
    d = ab[kd].copy()
    rows = np.zeros((N + w, w + 1))
    rows[w:, 0] = 1.0
    for m in range(1, kd + 1):
        rows[w:w + N - m, m] = ab[kd - m, m:] / d[:N - m]
    return rows, 1.0 / (d * d)


def band_rows(A, kd: int) -> np.ndarray:
    """B[i, kd + m] = A[i, i + m], |m| <= kd, of a sparse matrix (rows padded with zeros)."""
    P = A.tocoo()
    B = np.zeros((A.shape[0], 2 * kd + 1))
    np.add.at(B, (P.row, kd + P.col - P.row), P.data)
    return B

@njit(cache=True)
def _solve8(rows, inv2, b):
    """band_solve for kd = 8: the last 8 values of each recurrence in registers."""
    N = inv2.shape[0]
    z1 = z2 = z3 = z4 = z5 = z6 = z7 = z8 = 0.0
    for j in range(N):  # (I + V^T) z = b; y = z / d^2
        r = j + 8
        s = b[j] - (rows[r - 8, 8] * z8 + rows[r - 7, 7] * z7 + rows[r - 6, 6] * z6 + rows[r - 5, 5] * z5
                    + rows[r - 4, 4] * z4 + rows[r - 3, 3] * z3 + rows[r - 2, 2] * z2)
        s -= rows[r - 1, 1] * z1  # the newest value last: one multiply-add on the recurrence
        z8, z7, z6, z5, z4, z3, z2, z1 = z7, z6, z5, z4, z3, z2, z1, s
        b[j] = s * inv2[j]
    z1 = z2 = z3 = z4 = z5 = z6 = z7 = z8 = 0.0
    for i in range(N - 1, -1, -1):  # (I + V) x = y
        r = i + 8
        s = b[i] - (rows[r, 8] * z8 + rows[r, 7] * z7 + rows[r, 6] * z6 + rows[r, 5] * z5 + rows[r, 4] * z4
                    + rows[r, 3] * z3 + rows[r, 2] * z2)
        s -= rows[r, 1] * z1
        z8, z7, z6, z5, z4, z3, z2, z1 = z7, z6, z5, z4, z3, z2, z1, s
        b[i] = s


@njit(cache=True, fastmath=True)
def _solve_any(rows, inv2, b):
    """band_solve for any kd: the wider bands of 3D lines (the planar ones are padded to _solve8's);
    fastmath lets LLVM split each row's sum into partial sums (the recurrence then need not wait
    on kd multiply-adds in a row; not measured apart on this contended machine)."""
    N, kd = inv2.shape[0], rows.shape[1] - 1
    for j in range(N):
        s = b[j]
        for m in range(min(kd, j), 0, -1):
            s -= rows[kd + j - m, m] * b[j - m]
        b[j] = s
    for j in range(N):
        b[j] *= inv2[j]
    for i in range(N - 1, -1, -1):
        s = b[i]
        for m in range(min(kd, N - 1 - i), 0, -1):
            s -= rows[kd + i, m] * b[i + m]
        b[i] = s


@njit(cache=True)
def _solve8x2(r0, i0, r1, i1, b):
    """_solve8 on both lanes of b at once (lane 0 at the even indices, lane 1 at the odd ones): the
    same operations per lane, two independent recurrences interleaved (the latency of one hides
    behind the other's)."""
    N = i0.shape[0]
    y1 = y2 = y3 = y4 = y5 = y6 = y7 = y8 = 0.0
    z1 = z2 = z3 = z4 = z5 = z6 = z7 = z8 = 0.0
    for j in range(N):
        r = j + 8
        s = b[2 * j] - (r0[r - 8, 8] * y8 + r0[r - 7, 7] * y7 + r0[r - 6, 6] * y6 + r0[r - 5, 5] * y5
                        + r0[r - 4, 4] * y4 + r0[r - 3, 3] * y3 + r0[r - 2, 2] * y2)
        t = b[2 * j + 1] - (r1[r - 8, 8] * z8 + r1[r - 7, 7] * z7 + r1[r - 6, 6] * z6 + r1[r - 5, 5] * z5
                            + r1[r - 4, 4] * z4 + r1[r - 3, 3] * z3 + r1[r - 2, 2] * z2)
        s -= r0[r - 1, 1] * y1
        t -= r1[r - 1, 1] * z1
        y8, y7, y6, y5, y4, y3, y2, y1 = y7, y6, y5, y4, y3, y2, y1, s
        z8, z7, z6, z5, z4, z3, z2, z1 = z7, z6, z5, z4, z3, z2, z1, t
        b[2 * j] = s * i0[j]
        b[2 * j + 1] = t * i1[j]
    y1 = y2 = y3 = y4 = y5 = y6 = y7 = y8 = 0.0
    z1 = z2 = z3 = z4 = z5 = z6 = z7 = z8 = 0.0
    for i in range(N - 1, -1, -1):
        r = i + 8
        s = b[2 * i] - (r0[r, 8] * y8 + r0[r, 7] * y7 + r0[r, 6] * y6 + r0[r, 5] * y5 + r0[r, 4] * y4
                        + r0[r, 3] * y3 + r0[r, 2] * y2)
        t = b[2 * i + 1] - (r1[r, 8] * z8 + r1[r, 7] * z7 + r1[r, 6] * z6 + r1[r, 5] * z5 + r1[r, 4] * z4
                            + r1[r, 3] * z3 + r1[r, 2] * z2)
        s -= r0[r, 1] * y1
        t -= r1[r, 1] * z1
        y8, y7, y6, y5, y4, y3, y2, y1 = y7, y6, y5, y4, y3, y2, y1, s
        z8, z7, z6, z5, z4, z3, z2, z1 = z7, z6, z5, z4, z3, z2, z1, t
        b[2 * i] = s
        b[2 * i + 1] = t


@njit(cache=True)
def _minus_cross(ln, b, x):
    """b -= E x (E: the entries of S between the lanes)."""
    for e in range(ln.i.shape[0]):
        b[ln.i[e]] -= ln.s[e] * x[ln.j[e]]


@njit(cache=True)
def lane_solve(ln, b, r, u):
    """Overwrite b with S^-1 b, S = B + E (B: the lanes apart, E: the entries between them), by
    block Jacobi x_k+1 = B^-1 (b - E x_k) from x_0 = B^-1 b: its error falls by rho(B^-1 E) a sweep
    (2.2e-6 on the EN line: one sweep, ``integrator.LaneFactors``); r, u: work vectors. The last
    sweep runs in b itself, which holds the right-hand side until then: one copy for one sweep."""
    if ln.sweeps == 0:
        _solve8x2(ln.rows0, ln.inv2_0, ln.rows1, ln.inv2_1, b)
        return
    r[:] = b
    _solve8x2(ln.rows0, ln.inv2_0, ln.rows1, ln.inv2_1, r)
    for _ in range(ln.sweeps - 1):
        u[:] = b
        _minus_cross(ln, u, r)
        _solve8x2(ln.rows0, ln.inv2_0, ln.rows1, ln.inv2_1, u)
        r[:] = u
    _minus_cross(ln, b, r)
    _solve8x2(ln.rows0, ln.inv2_0, ln.rows1, ln.inv2_1, b)


@njit(cache=True)
def solve(band, b, r, u):
    """Overwrite b with S^-1 b: by lanes where the model has them (``lane_solve``), else whole."""
    if band.lanes.inv2_0.shape[0] and band.lanes.sweeps >= 0:
        lane_solve(band.lanes, b, r, u)
    else:
        band_solve(band.rows, band.inv2, b)


@njit(cache=True)
def band_solve(rows, inv2, b):
    """Overwrite b with S^-1 b (the factor as ``factor_rows`` writes it)."""
    if rows.shape[1] == KD_FIXED + 1:
        _solve8(rows, inv2, b)
    else:
        _solve_any(rows, inv2, b)


TINY = 1e-40  # a column's entries below this fraction of its largest are left out (far below round-off)


@njit(cache=True)
def column_solve(rows, inv2, b, j0, j1):
    """Overwrite b, zero except on [j0, j1], with S^-1 b where that is not negligible, and return
    the window (lo, hi) outside which b stays zero. S^-1 decays fast away from the right-hand side
    (S is mass-dominated: below 1e-30 of its peak within ~120 coordinates on the EN line), so a column costs a few
    hundred rows of the recurrences instead of the whole line. Each pass stops after kd consecutive
    negligible values, past the right-hand side: the recurrence continues from those alone."""
    N, kd = inv2.shape[0], rows.shape[1] - 1
    big, quiet, hi = 0.0, 0, N
    for j in range(j0, N):  # (I + V^T) z = b from the first nonzero on
        s = b[j]
        for m in range(min(kd, j - j0), 0, -1):
            s -= rows[kd + j - m, m] * b[j - m]
        b[j] = s
        big = max(big, abs(s))
        quiet = quiet + 1 if abs(s) <= TINY * big else 0
        if quiet >= kd and j > j1:
            hi = j + 1
            break
    for j in range(j0, hi):
        b[j] *= inv2[j]
    big, quiet, lo = 0.0, 0, 0
    for i in range(hi - 1, -1, -1):  # (I + V) x = y from the last nonzero down
        s = b[i]
        for m in range(min(kd, hi - 1 - i), 0, -1):
            s -= rows[kd + i, m] * b[i + m]
        b[i] = s
        big = max(big, abs(s))
        quiet = quiet + 1 if abs(s) <= TINY * big else 0
        if quiet >= kd and i < j0:
            lo = i
            break
    return lo, hi


@njit(cache=True, fastmath=True)
def band_products(BK, BD, qp, vp, y):
    """y += K q + D v, K and D as ``band_rows`` writes them, q and v padded by kd zeros each side
    (fastmath: the row's dot product is summed in any order)."""
    N, w = BK.shape
    for i in range(N):
        s = 0.0
        for t in range(w):
            s += BK[i, t] * qp[i + t] + BD[i, t] * vp[i + t]
        y[i] += s


def half_band(K, D) -> np.ndarray:
    """G[m, 8 + i] = K[i, i + m], G[9 + m, 8 + i] = D[i, i + m], m = 0..8, of symmetric K, D of
    half-bandwidth <= 8 (upper triangles; K and D equal their transposes to round-off, and S's
    factor is built from the same upper triangles); 8 zero columns in front, so that the lower
    triangle's G[m, 8 + i - m] reads 0 above the first row."""
    N = K.shape[0]
    G = np.zeros((2 * (KD_FIXED + 1), N + KD_FIXED))
    for base, A in ((0, K), (KD_FIXED + 1, D)):
        P = A.tocoo()
        up = P.col >= P.row
        m = P.col[up] - P.row[up]
        if m.size and m.max() > KD_FIXED:
            raise ValueError(f"half_band: half-bandwidth {m.max()} > {KD_FIXED}")
        np.add.at(G, (base + m, KD_FIXED + P.row[up]), P.data[up])
    return G


@njit(cache=True, fastmath=True)
def _sym_rows(G, qp, vp, y, i0, i1):
    """Rows i0 .. i1 - 1 of sym_products8."""
    # through uint32: LLVM then knows every index below is >= 0, so it emits no negative-index
    # wraparound select and vectorises the loop (it cannot tell from i0 >= 0 alone)
    for i in range(np.int64(np.uint32(i0)), np.int64(np.uint32(i1))):
        r = i + 8
        y[i] += (G[0, r] * qp[r] + G[1, r] * qp[r + 1] + G[2, r] * qp[r + 2] + G[3, r] * qp[r + 3]
                 + G[4, r] * qp[r + 4] + G[5, r] * qp[r + 5] + G[6, r] * qp[r + 6] + G[7, r] * qp[r + 7]
                 + G[8, r] * qp[r + 8]
                 + G[1, r - 1] * qp[r - 1] + G[2, r - 2] * qp[r - 2] + G[3, r - 3] * qp[r - 3]
                 + G[4, r - 4] * qp[r - 4] + G[5, r - 5] * qp[r - 5] + G[6, r - 6] * qp[r - 6]
                 + G[7, r - 7] * qp[r - 7] + G[8, r - 8] * qp[r - 8]
                 + G[9, r] * vp[r] + G[10, r] * vp[r + 1] + G[11, r] * vp[r + 2] + G[12, r] * vp[r + 3]
                 + G[13, r] * vp[r + 4] + G[14, r] * vp[r + 5] + G[15, r] * vp[r + 6] + G[16, r] * vp[r + 7]
                 + G[17, r] * vp[r + 8]
                 + G[10, r - 1] * vp[r - 1] + G[11, r - 2] * vp[r - 2] + G[12, r - 3] * vp[r - 3]
                 + G[13, r - 4] * vp[r - 4] + G[14, r - 5] * vp[r - 5] + G[15, r - 6] * vp[r - 6]
                 + G[16, r - 7] * vp[r - 7] + G[17, r - 8] * vp[r - 8])


@njit(cache=True)
def sym_products8(G, qp, vp, y):
    """y += K q + D v from ``half_band``'s G, q and v padded by 8 zeros each side: row i's 17 terms
    of each matrix, the lower triangle's read from the upper one's diagonals (G[m, r - m]); one
    expression per row, vectorised across rows (fastmath: summed in any order)."""
    _sym_rows(G, qp, vp, y, 0, y.shape[0])


def lane_band(K, D) -> np.ndarray:
    """G[m, 16 + i] = K[i, i + 2m], G[9 + m, 16 + i] = D[i, i + 2m], m = 0..8, of a model numbered
    in two lanes: ``half_band`` on every other diagonal (within a lane a coordinate's neighbours
    are an even number of indices away, the odd diagonals are the few entries between the lanes:
    ``Lanes.i``, ``j``); 16 zero columns in front."""
    N = K.shape[0]
    G = np.zeros((2 * (KD_FIXED + 1), N + LANE_PAD))
    for base, A in ((0, K), (KD_FIXED + 1, D)):
        P = A.tocoo()
        m = P.col - P.row
        up = (m >= 0) & (m % 2 == 0)
        if up.any() and m[up].max() > LANE_PAD:
            raise ValueError(f"lane_band: a lane's half-bandwidth {m[up].max() // 2} > {KD_FIXED}")
        np.add.at(G, (base + m[up] // 2, LANE_PAD + P.row[up]), P.data[up])
    return G


@njit(cache=True, fastmath=True)
def _lane_rows(G, qp, vp, y, i0, i1):
    """Rows i0 .. i1 - 1 of K q + D v within the lanes (``_sym_rows`` with the offsets doubled)."""
    for i in range(np.int64(np.uint32(i0)), np.int64(np.uint32(i1))):
        r = i + 16
        y[i] += (G[0, r] * qp[r] + G[1, r] * qp[r + 2] + G[2, r] * qp[r + 4] + G[3, r] * qp[r + 6]
                 + G[4, r] * qp[r + 8] + G[5, r] * qp[r + 10] + G[6, r] * qp[r + 12] + G[7, r] * qp[r + 14]
                 + G[8, r] * qp[r + 16]
                 + G[1, r - 2] * qp[r - 2] + G[2, r - 4] * qp[r - 4] + G[3, r - 6] * qp[r - 6]
                 + G[4, r - 8] * qp[r - 8] + G[5, r - 10] * qp[r - 10] + G[6, r - 12] * qp[r - 12]
                 + G[7, r - 14] * qp[r - 14] + G[8, r - 16] * qp[r - 16]
                 + G[9, r] * vp[r] + G[10, r] * vp[r + 2] + G[11, r] * vp[r + 4] + G[12, r] * vp[r + 6]
                 + G[13, r] * vp[r + 8] + G[14, r] * vp[r + 10] + G[15, r] * vp[r + 12] + G[16, r] * vp[r + 14]
                 + G[17, r] * vp[r + 16]
                 + G[10, r - 2] * vp[r - 2] + G[11, r - 4] * vp[r - 4] + G[12, r - 6] * vp[r - 6]
                 + G[13, r - 8] * vp[r - 8] + G[14, r - 10] * vp[r - 10] + G[15, r - 12] * vp[r - 12]
                 + G[16, r - 14] * vp[r - 14] + G[17, r - 16] * vp[r - 16])


@njit(cache=True)
def lane_products(ln, qp, vp, y):
    """y += K q + D v of a two-lane model: within the lanes, then the entries between them."""
    _lane_rows(ln.g, qp, vp, y, 0, y.shape[0])
    for e in range(ln.i.shape[0]):
        j = ln.j[e] + LANE_PAD
        y[ln.i[e]] += ln.k[e] * qp[j] + ln.d[e] * vp[j]


@njit(cache=True)
def products(band, qp, vp, y):
    """y += K q + D v with the band's storage: ``lane_band`` (a two-lane model), ``half_band``
    (d_band empty) or full rows."""
    if band.lanes.g.shape[0]:
        lane_products(band.lanes, qp, vp, y)
    elif band.d_band.shape[0] == 0:
        sym_products8(band.k_band, qp, vp, y)
    else:
        band_products(band.k_band, band.d_band, qp, vp, y)


@njit(cache=True)
def banded_cholesky(ab):
    """Overwrite ``ab`` (LAPACK's upper band storage, ``ab[kd + i - j, j] = S[i, j]``, i <= j) with
    S's Cholesky factor U (S = U^T U) in the same storage, as ``dpbtrf(ab, lower=0)`` does; returns
    0, or the 1-based column where S is not positive definite (tests/solver/test_fast3d.py binds
    the two)."""
    kd, N = ab.shape[0] - 1, ab.shape[1]
    for j in range(N):
        s = ab[kd, j]
        for k in range(max(0, j - kd), j):
            u = ab[kd + k - j, j]
            s -= u * u
        if s <= 0.0:
            return j + 1
        d = np.sqrt(s)
        ab[kd, j] = d
        for i in range(j + 1, min(N, j + kd + 1)):
            v = ab[kd + j - i, i]
            for k in range(max(0, i - kd), j):
                v -= ab[kd + k - j, j] * ab[kd + k - i, i]
            ab[kd + j - i, i] = v / d
    return 0
