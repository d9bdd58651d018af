"""The fast solver's time step in compiled code (numba): predictor, non-linear forces, low-rank
(Woodbury) Newton correction and the banded back-substitution, for many steps per call.

The same algorithm as ``fast.Integrator`` (the numpy reference it is tested against, step for
step), with these data layouts:

- the Newton matrix S = U^T U by its banded Cholesky factor (LAPACK ``dpbtrf``, upper) written as
  U = diag(d) (I + V), V strictly upper: ``Rp[kd + j, m] = V[j, j + m]`` (kd zero rows on top, so the
  forward pass reads V's columns without a negative index), ``inv2[j] = 1 / d_j^2``. A solve is two
  recurrences of one fused multiply-add each per unknown (``factor_rows``); with kd = 8 (the two-wire
  lines; smaller bands are padded to it) the last kd values are kept in registers, since the
  recurrences are latency-bound, not flop-bound;
- K and D (symmetric) by the diagonals of their upper triangles, ``G[m, 8 + i] = K[i, i + m]``,
  ``G[9 + m, 8 + i] = D[i, i + m]`` (``half_band``, half-bandwidth <= 8: 9 diagonals each instead of
  a full band's 17, so the step reads half the bytes, which is its cost once the bands leave the L2
  cache on long lines), multiplied with q*, v* held in arrays padded by 8 zeros at each end (``qp``,
  ``vp``; q*, v* are views into them): all 34 terms of a row in one expression, which LLVM
  vectorises across rows (``sym_products8``). Wider bands: full bands by rows, one dot product per
  row (``band_rows``, ``band_products``);
- per contact its five coordinates (strip, then the CW element's y0, y0', y1, y1'), their columns
  of S^-1 (kept while the strip stays in the element, the shared node's columns carried over to
  the next element by relabelling rows, ``slot``), per dropper S^-1 (e_top - e_bottom), solved when
  it first goes slack; each column only where it is not negligible (``column_solve``: a window of
  a few hundred coordinates, ``win``), which is also all that S^-1 w is summed and added over.

A strip is either a coordinate of the model (weight w0 = 1: the lumped chain's head) or moves as
given from outside (w0 = 0, its height and velocity in ``ext``, updated before each step: the
co-simulation with an Exudyn pantograph, ``solver/fast_cosim.py``).

The contact law here is ``contact.moving_contact.contact_force`` (tests/solver/test_fast_kernel.py
checks them against each other).
"""
from __future__ import annotations

import numpy as np
from numba import njit

# parameter vector layout (floats)
P_H, P_AM, P_AF, P_GAMMA, P_CA, P_BQ, P_GV, P_C1, P_C2, P_TOL, P_K, P_E, P_C = range(13)
OK, NEWTON_FAILED, NOT_FINITE = 0, 1, 2
MAX_NEWTON = 12


KD_FIXED = 8  # the band the register-window solve is written for (two wires: 8)


def factor_rows(ab: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(Rp, inv2) of a LAPACK upper banded Cholesky factor ``ab`` (``dpbtrf``, lower=0); bands
    narrower than ``KD_FIXED`` are padded to it with zeros (same arithmetic on zeros: same result)."""
    kd, N = ab.shape[0] - 1, ab.shape[1]
    w = max(kd, KD_FIXED)
    d = ab[kd].copy()
    Rp = np.zeros((N + w, w + 1))
    Rp[w:, 0] = 1.0
    for m in range(1, kd + 1):
        Rp[w:w + N - m, m] = ab[kd - m, m:] / d[:N - m]
    return Rp, 1.0 / (d * d)


def band_rows(A, kd: int) -> np.ndarray:
    """B[i, kd + m] = A[i, i + m], |m| <= kd, of a sparse matrix (rows padded with zeros)."""
    P = A.tocoo()
    B = np.zeros((A.shape[0], 2 * kd + 1))
    np.add.at(B, (P.row, kd + P.col - P.row), P.data)
    return B


@njit(cache=True)
def _solve8(Rp, inv2, b):
    """band_solve for kd = 8: the last 8 values of each recurrence in registers."""
    N = inv2.shape[0]
    z1 = z2 = z3 = z4 = z5 = z6 = z7 = z8 = 0.0
    for j in range(N):  # (I + V^T) z = b; y = z / d^2
        r = j + 8
        s = b[j] - (Rp[r - 8, 8] * z8 + Rp[r - 7, 7] * z7 + Rp[r - 6, 6] * z6 + Rp[r - 5, 5] * z5
                    + Rp[r - 4, 4] * z4 + Rp[r - 3, 3] * z3 + Rp[r - 2, 2] * z2)
        s -= Rp[r - 1, 1] * z1  # the newest value last: one multiply-add on the recurrence
        z8, z7, z6, z5, z4, z3, z2, z1 = z7, z6, z5, z4, z3, z2, z1, s
        b[j] = s * inv2[j]
    z1 = z2 = z3 = z4 = z5 = z6 = z7 = z8 = 0.0
    for i in range(N - 1, -1, -1):  # (I + V) x = y
        r = i + 8
        s = b[i] - (Rp[r, 8] * z8 + Rp[r, 7] * z7 + Rp[r, 6] * z6 + Rp[r, 5] * z5 + Rp[r, 4] * z4
                    + Rp[r, 3] * z3 + Rp[r, 2] * z2)
        s -= Rp[r, 1] * z1
        z8, z7, z6, z5, z4, z3, z2, z1 = z7, z6, z5, z4, z3, z2, z1, s
        b[i] = s


@njit(cache=True)
def _solve_any(Rp, inv2, b):
    """band_solve for any kd (the newest value last in each sum, as in _solve8)."""
    N, kd = inv2.shape[0], Rp.shape[1] - 1
    for j in range(N):
        s = b[j]
        for m in range(min(kd, j), 0, -1):
            s -= Rp[kd + j - m, m] * b[j - m]
        b[j] = s
    for j in range(N):
        b[j] *= inv2[j]
    for i in range(N - 1, -1, -1):
        s = b[i]
        for m in range(min(kd, N - 1 - i), 0, -1):
            s -= Rp[kd + i, m] * b[i + m]
        b[i] = s


@njit(cache=True)
def band_solve(Rp, inv2, b):
    """Overwrite b with S^-1 b (the factor as ``factor_rows`` writes it)."""
    if Rp.shape[1] == KD_FIXED + 1:
        _solve8(Rp, inv2, b)
    else:
        _solve_any(Rp, inv2, b)


TINY = 1e-40  # a column's entries below this fraction of its largest are left out (far below round-off)


@njit(cache=True)
def column_solve(Rp, inv2, b, j0, j1):
    """Overwrite b, zero except on [j0, j1], with S^-1 b where that is not negligible, and return
    the window (lo, hi) outside which b stays zero. S^-1 decays fast away from the right-hand side
    (S is mass-dominated: below 1e-30 of its peak within ~120 coordinates on the EN line), so a column costs a few
    hundred rows of the recurrences instead of the whole line. Each pass stops after kd consecutive
    negligible values, past the right-hand side: the recurrence continues from those alone."""
    N, kd = inv2.shape[0], Rp.shape[1] - 1
    big, quiet, hi = 0.0, 0, N
    for j in range(j0, N):  # (I + V^T) z = b from the first nonzero on
        s = b[j]
        for m in range(min(kd, j - j0), 0, -1):
            s -= Rp[kd + j - m, m] * b[j - m]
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
            s -= Rp[kd + i, m] * b[i + m]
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


@njit(cache=True)
def products(band, qp, vp, y):
    """y += K q + D v with the band's storage: ``half_band`` (band[3] empty) or full rows."""
    if band[3].shape[0] == 0:
        sym_products8(band[2], qp, vp, y)
    else:
        band_products(band[2], band[3], qp, vp, y)


@njit(cache=True)
def contact_law(p, gap, rate):
    """(force, d force / d gap) of the penalty law F = k g^e + c dg/dt, F >= 0."""
    if gap <= 0.0:
        return 0.0, 0.0
    k, e = p[P_K], p[P_E]
    f = k * (gap if e == 1.0 else gap ** e) + p[P_C] * rate
    if f <= 0.0:
        return 0.0, 0.0
    return f, k * (1.0 if e == 1.0 else e * gap ** (e - 1.0))


@njit(cache=True)
def small_solve(A, b):
    """Solve A g = b (a few unknowns) by Gaussian elimination with partial pivoting; overwrites both."""
    m = b.shape[0]
    for c in range(m):
        p = c
        for r in range(c + 1, m):
            if abs(A[r, c]) > abs(A[p, c]):
                p = r
        if p != c:
            for k in range(m):
                A[c, k], A[p, k] = A[p, k], A[c, k]
            b[c], b[p] = b[p], b[c]
        for r in range(c + 1, m):
            f = A[r, c] / A[c, c]
            for k in range(c, m):
                A[r, k] -= f * A[c, k]
            b[r] -= f * b[c]
    for c in range(m - 1, -1, -1):
        s = b[c]
        for k in range(c + 1, m):
            s -= A[c, k] * b[k]
        b[c] = s / A[c, c]
    return b


@njit(cache=True)
def _new_element(c, e, cw, cs, Rp, inv2):
    """Contact c enters CW element e: its coordinates, and their S^-1 columns (the shared node's
    kept where the previous element has it: its rows are relabelled, not copied)."""
    elem_dofs = cw[2]
    widx, cols, seg, win, slot = cs[0], cs[1], cs[2], cs[5], cs[8]
    used = np.zeros(5, np.bool_)
    used[0] = True  # row 0: the strip's own column
    new = np.full(5, -1, np.int64)
    new[0] = 0
    for p in range(1, 5):
        j = elem_dofs[e, p - 1]
        if seg[c] >= 0:
            for o in range(1, 5):
                if widx[c, o] == j:
                    new[p] = slot[c, o]
                    used[slot[c, o]] = True
    for p in range(1, 5):
        if new[p] < 0:
            r = 1
            while used[r]:
                r += 1
            used[r] = True
            new[p] = r
            cols[c, r, win[c, r, 0]:win[c, r, 1]] = 0.0
            j = elem_dofs[e, p - 1]
            cols[c, r, j] = 1.0
            win[c, r, 0], win[c, r, 1] = column_solve(Rp, inv2, cols[c, r], j, j)
    for p in range(1, 5):
        widx[c, p] = elem_dofs[e, p - 1]
        slot[c, p] = new[p]
    seg[c] = e


@njit(cache=True)
def place(t, ct, cw, cs, Rp, inv2):
    """Put every strip at x0 + v t: its element (and the S^-1 columns of its coordinates), its
    weights w = (1, -N0, -N1, -N2, -N3) and the reference part of the gap."""
    strip, x0, speed, ref_s, w0 = ct[0], ct[1], ct[2], ct[3], ct[4]
    node_x, chord, elem_dofs, ref = cw
    seg, w, ref_w = cs[2], cs[3], cs[4]
    n_el = chord.shape[0]
    for c in range(strip.shape[0]):
        x = x0[c] + speed * t
        e = seg[c]
        if not (0 <= e < n_el and node_x[e] <= x < node_x[e + 1]):
            e = np.searchsorted(node_x, x, side="right") - 1
            e = min(max(e, 0), n_el - 1)
            _new_element(c, e, cw, cs, Rp, inv2)
        xi = (x - node_x[e]) / (node_x[e + 1] - node_x[e])
        ln = chord[e]
        x2, x3 = xi * xi, xi * xi * xi
        s0, s1, s2, s3 = 1 - 3 * x2 + 2 * x3, ln * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, ln * (-x2 + x3)
        w[c, 0], w[c, 1], w[c, 2], w[c, 3], w[c, 4] = w0[c], -s0, -s1, -s2, -s3
        ref_w[c] = s0 * ref[e, 0] + s1 * ref[e, 1] + s2 * ref[e, 2] + s3 * ref[e, 3]


@njit(cache=True)
def nonlinear(p, qs, vs, x, ct, cs, dr, ds, st, out):
    """Add the slack droppers' corrections, the bump stops and the contact forces at
    q = q* + bq x, v = v* + gv x to ``out``; marks the slack droppers, keeps contact F and kappa."""
    bq, gv = p[P_BQ], p[P_GV]
    di, dj, dk, dc, u0 = dr
    slack = ds[0]
    for d in range(di.shape[0]):
        i, j = di[d], dj[d]
        u = (qs[i] + bq * x[i]) - (qs[j] + bq * x[j]) - u0[d]
        slack[d] = u <= 0.0
        if u <= 0.0:
            fs = dk[d] * u
            if dc[d] != 0.0:
                fs += dc[d] * ((vs[i] + gv * x[i]) - (vs[j] + gv * x[j]))
            out[i] += fs
            out[j] -= fs
    si, sj, sk, limit, side = st
    for s in range(si.shape[0]):
        i, j = si[s], sj[s]
        u = qs[i] + bq * x[i] - ((qs[j] + bq * x[j]) if j >= 0 else 0.0)
        if (u - limit[s]) * side[s] > 0:
            fs = sk[s] * (u - limit[s])
            out[i] -= fs
            if j >= 0:
                out[j] += fs
    widx, w, ref_w, force, kappa = cs[0], cs[3], cs[4], cs[6], cs[7]
    ref_s, ext = ct[3], ct[5]
    for c in range(widx.shape[0]):
        wx, wq, wv = 0.0, ext[c, 0], ext[c, 1]
        for k in range(5):
            j = widx[c, k]
            wx += w[c, k] * x[j]
            wq += w[c, k] * qs[j]
            wv += w[c, k] * vs[j]
        gap = ref_s[c] - ref_w[c] + wq + bq * wx
        f, dfdg = contact_law(p, gap, wv + gv * wx)
        force[c] = f
        kappa[c] = dfdg * bq + p[P_C] * gv if f > 0.0 else 0.0
        for k in range(5):
            out[widx[c, k]] -= f * w[c, k]


@njit(cache=True)
def _dropper_column(d, dr, ds, Rp, inv2):
    """S^-1 (e_top - e_bottom) of dropper d, solved the first time it is needed."""
    have, ud, dwin = ds[1], ds[2], ds[3]
    if not have[d]:
        i, j = dr[0][d], dr[1][d]
        ud[d, i], ud[d, j] = 1.0, -1.0
        dwin[d, 0], dwin[d, 1] = column_solve(Rp, inv2, ud[d], min(i, j), max(i, j))
        have[d] = True


@njit(cache=True)
def _terms(p, cs, dr, ds, Rp, inv2):
    """The force terms whose tangent is not in S, contacts first, then slack droppers: per term its
    coordinates, weights, kappa, and where its S^-1 w is (0: contact, 1: dropper; which)."""
    widx, w, kappa = cs[0], cs[3], cs[7]
    n_c = widx.shape[0]
    slack = ds[0]
    n_s = 0
    for d in range(slack.shape[0]):
        if slack[d]:
            n_s += 1
    m = n_c + n_s
    idx = np.full((m, 5), -1, np.int64)
    val = np.zeros((m, 5))
    kd = np.zeros(m)
    src = np.zeros((m, 2), np.int64)
    for c in range(n_c):
        idx[c], val[c], kd[c], src[c, 1] = widx[c], w[c], kappa[c], c
    t = n_c
    for d in range(slack.shape[0]):
        if slack[d]:
            idx[t, 0], idx[t, 1], val[t, 0], val[t, 1] = dr[0][d], dr[1][d], 1.0, -1.0
            kd[t] = -(dr[2][d] * p[P_BQ] + dr[3][d] * p[P_GV])
            _dropper_column(d, dr, ds, Rp, inv2)
            src[t, 0], src[t, 1] = 1, d
            t += 1
    return idx, val, kd, src


@njit(cache=True)
def _term_at(src, b, j, cs, ds):
    """Entry j of term b's S^-1 w."""
    k = src[b, 1]
    if src[b, 0] == 1:
        return ds[2][k, j]
    cols, w, slot = cs[1], cs[3], cs[8]
    return (w[k, 0] * cols[k, 0, j] + w[k, 1] * cols[k, slot[k, 1], j] + w[k, 2] * cols[k, slot[k, 2], j]
            + w[k, 3] * cols[k, slot[k, 3], j] + w[k, 4] * cols[k, slot[k, 4], j])


@njit(cache=True)
def _term_axpy(src, b, gb, xt, cs, ds):
    """xt += gb S^-1 w of term b, over the columns' windows only."""
    k = src[b, 1]
    if src[b, 0] == 1:
        ud, dwin = ds[2], ds[3]
        for i in range(dwin[k, 0], dwin[k, 1]):
            xt[i] += gb * ud[k, i]
        return
    cols, w, win, slot = cs[1], cs[3], cs[5], cs[8]
    for p in range(5):
        r = slot[k, p]
        f = gb * w[k, p]
        if f != 0.0:
            for i in range(win[k, r, 0], win[k, r, 1]):
                xt[i] += f * cols[k, r, i]


@njit(cache=True)
def low_rank_correction(x, xt, idx, val, kd, src, cs, ds):
    """Newton's update with J = S + W diag(kappa) W^T from the update xt with S alone: overwrites
    xt with it and returns g (W g enters the residual)."""
    m = kd.shape[0]
    g = np.zeros(m)
    if not np.any(kd != 0.0):
        return g
    A = np.eye(m)
    wd = np.zeros(m)
    for b in range(m):
        for a in range(m):
            for k in range(5):
                j = idx[a, k]
                if j >= 0:
                    A[a, b] += kd[a] * val[a, k] * _term_at(src, b, j, cs, ds)
    for a in range(m):
        for k in range(5):
            j = idx[a, k]
            if j >= 0:
                wd[a] += val[a, k] * (x[j] - xt[j])
        wd[a] *= kd[a]
    if m == 1:
        g[0] = wd[0] / A[0, 0]
    else:
        g = small_solve(A, wd)
    for b in range(m):
        if g[b] != 0.0:
            _term_axpy(src, b, g[b], xt, cs, ds)
    return g


@njit(cache=True)
def predict_vectors(p, vec, f0, c):
    """q*, v*, a* from t_n (one branch-free pass; Newmark: s_a = 0); c = -f, the products to come."""
    q, v, a, acc, qs, vs, a_star = vec[0], vec[1], vec[2], vec[3], vec[4], vec[5], vec[6]
    h, am, af, gamma = p[P_H], p[P_AM], p[P_AF], p[P_GAMMA]
    c1, c2 = p[P_C1], p[P_C2]
    s_acc, s_a = af / (1 - am), am / (1 - am)
    hg, h1g = h * gamma, h * (1 - gamma)
    for i in range(q.shape[0]):
        ast = acc[i] * s_acc - s_a * a[i]
        a_star[i] = ast
        qs[i] = a[i] * c1 + q[i] + h * v[i] + c2 * ast
        vs[i] = a[i] * h1g + v[i] + hg * ast
        c[i] = -f0[i]


@njit(cache=True)
def predict(p, vec, band, f0, c):
    """q*, v*, a* from t_n; c = K q* + D v* - f (q*, v*: views into the padded vec[7], vec[8])."""
    predict_vectors(p, vec, f0, c)
    products(band, vec[7], vec[8], c)


@njit(cache=True)
def _nonlinear_residual(f, f_new, idx, g, val, ct, cs, dr, st):
    """max |f - f_new + W g| (the Newton residual, nonzero only on the non-linear elements'
    coordinates); leaves f zero there (f is zero everywhere else)."""
    for a in range(g.shape[0]):
        for k in range(5):
            if idx[a, k] >= 0:
                f[idx[a, k]] += g[a] * val[a, k]
    largest = 0.0
    for group in (dr[0], dr[1], st[0], st[1]):
        for j in group:
            if j >= 0:
                largest = max(largest, abs(f[j] - f_new[j]))
    widx = cs[0]
    for c in range(widx.shape[0]):
        for k in range(5):
            j = widx[c, k]
            largest = max(largest, abs(f[j] - f_new[j]))
    for group in (dr[0], dr[1], st[0], st[1]):
        for j in group:
            if j >= 0:
                f[j] = 0.0
    for c in range(widx.shape[0]):
        for k in range(5):
            f[widx[c, k]] = 0.0
    return largest


@njit(cache=True)
def newton_rhs(p, vec, c, ct, cs, dr, ds, st, work):
    """Newton's start: the non-linear forces f at the predicted accelerations, and the first
    right-hand side f - c in work[2] (solved with S next: alone, or with other cases' in a batch)."""
    f, xt, x = work[0], work[2], work[3]
    x[:] = vec[3]
    nonlinear(p, vec[4], vec[5], x, ct, cs, dr, ds, st, f)
    for i in range(x.shape[0]):
        xt[i] = f[i] - c[i]


@njit(cache=True)
def newton_solved(p, vec, band, c, ct, cs, dr, ds, st, work):
    """Newton from its first right-hand side solved with S (work[2] = S^-1 (f - c)): the
    accelerations at t_n+1 into vec[3] (acc); returns the number of back-substitutions, or -1 if
    Newton did not converge. The non-linear force vectors (work[0], work[1]) are zero outside the
    non-linear elements' coordinates on entry and are left so."""
    qs, vs = vec[4], vec[5]
    Rp, inv2 = band[0], band[1]
    f, f_new, xt, x = work[0], work[1], work[2], work[3]
    N = x.shape[0]
    for it in range(MAX_NEWTON):
        if it > 0:
            for i in range(N):
                xt[i] = f[i] - c[i]
            band_solve(Rp, inv2, xt)
        idx, val, kd, src = _terms(p, cs, dr, ds, Rp, inv2)
        g = low_rank_correction(x, xt, idx, val, kd, src, cs, ds)
        x, xt = xt, x  # the new iterate; the old one's buffer is free
        nonlinear(p, qs, vs, x, ct, cs, dr, ds, st, f_new)
        # the residual S x + c - f(x) without a product with S: S x = f - c + W g
        largest = _nonlinear_residual(f, f_new, idx, g, val, ct, cs, dr, st)
        f, f_new = f_new, f
        if largest <= p[P_TOL]:
            vec[3][:] = x
            _nonlinear_residual(f, f, idx, g[:0], val, ct, cs, dr, st)  # zero f for the next step
            return it + 1
    return -1


@njit(cache=True)
def newton(p, vec, band, c, ct, cs, dr, ds, st, work):
    """The accelerations at t_n+1 into vec[3] (acc): ``newton_rhs``, the solve, ``newton_solved``."""
    newton_rhs(p, vec, c, ct, cs, dr, ds, st, work)
    band_solve(band[0], band[1], work[2])
    return newton_solved(p, vec, band, c, ct, cs, dr, ds, st, work)


@njit(cache=True)
def _finite(acc):
    """False if the accelerations are no longer finite (summed in four independent partial sums:
    one sum would be a chain of dependent additions as long as the line)."""
    s0 = s1 = s2 = s3 = 0.0
    N = acc.shape[0]
    for i in range(0, N - 3, 4):
        s0 += acc[i]
        s1 += acc[i + 1]
        s2 += acc[i + 2]
        s3 += acc[i + 3]
    for i in range(N - N % 4, N):
        s0 += acc[i]
    return np.isfinite(s0 + s1 + s2 + s3)


@njit(cache=True)
def _update(p, q, v, a, acc, qs, vs, a_star):
    """The state at t_n+1 from its accelerations; False if they are no longer finite."""
    ca, bq, gv = p[P_CA], p[P_BQ], p[P_GV]
    for i in range(q.shape[0]):
        x = acc[i]
        a[i] = a_star[i] + ca * x
        q[i] = qs[i] + bq * x
        v[i] = vs[i] + gv * x
    return _finite(acc)


@njit(cache=True)
def _update_predict(p, vec, f0, c):
    """_update, then predict_vectors for the next step, in one pass: the state just written is
    not read back from memory (the same operations in the same order: the same result to the bit)."""
    q, v, a, acc, qs, vs, a_star = vec[0], vec[1], vec[2], vec[3], vec[4], vec[5], vec[6]
    ca, bq, gv = p[P_CA], p[P_BQ], p[P_GV]
    h, am, af, gamma = p[P_H], p[P_AM], p[P_AF], p[P_GAMMA]
    c1, c2 = p[P_C1], p[P_C2]
    s_acc, s_a = af / (1 - am), am / (1 - am)
    hg, h1g = h * gamma, h * (1 - gamma)
    for i in range(q.shape[0]):
        x = acc[i]
        ai = a_star[i] + ca * x
        qi = qs[i] + bq * x
        vi = vs[i] + gv * x
        a[i], q[i], v[i] = ai, qi, vi
        ast = x * s_acc - s_a * ai
        a_star[i] = ast
        qs[i] = ai * c1 + qi + h * vi + c2 * ast
        vs[i] = ai * h1g + vi + hg * ast
        c[i] = -f0[i]
    return _finite(acc)


@njit(cache=True)
def run_steps(first, count, p, vec, band, f0, ct, cw, cs, dr, ds, st, up_dofs, work, rec):
    """Steps first .. first + count - 1 (step k ends at t = k h); records contact force, strip
    height and support heights per step into rec[0..2] (row = step - first). Returns (status,
    steps done, back-substitutions)."""
    q, v, a, acc, qs, vs, a_star = vec[0], vec[1], vec[2], vec[3], vec[4], vec[5], vec[6]
    c = work[4]
    Rp, inv2 = band[0], band[1]
    solves = 0
    strip, ref_s = ct[0], ct[3]
    for k in range(count):
        t = (first + k) * p[P_H]
        place(t, ct, cw, cs, Rp, inv2)
        if k == 0:  # later steps' predictors ran fused with the update before them
            predict_vectors(p, vec, f0, c)
        products(band, vec[7], vec[8], c)
        n = newton(p, vec, band, c, ct, cs, dr, ds, st, work)
        if n < 0:
            return NEWTON_FAILED, k, solves
        solves += n
        # the last step of a call updates only: callers may read or change the state in between
        finite = _update_predict(p, vec, f0, c) if k + 1 < count else _update(p, q, v, a, acc, qs, vs, a_star)
        if not finite:
            return NOT_FINITE, k, solves
        for j in range(strip.shape[0]):
            rec[0][k, j] = cs[6][j]
            rec[1][k, j] = ref_s[j] + q[strip[j]]
        for j in range(up_dofs.shape[0]):
            rec[2][k, j] = q[up_dofs[j]]
    return OK, count, solves


# -- several cases with the same S in lock-step (fast.run_batch) -----------------------------------

BLOCK = 512  # rows of the half bands (74 kB) kept in cache while every case's products use them


@njit(cache=True)
def products_many(band, QP, VP, C, live):
    """C[c] += K QP[c] + D VP[c] for the cases c in ``live``, the bands read once for all of them
    (block by block)."""
    N = C.shape[1]
    if band[3].shape[0] != 0:
        for c in live:
            band_products(band[2], band[3], QP[c], VP[c], C[c])
        return
    for i0 in range(0, N, BLOCK):
        i1 = min(i0 + BLOCK, N)
        for c in live:
            _sym_rows(band[2], QP[c], VP[c], C[c], i0, i1)


@njit(cache=True)
def solve_many(Rp, inv2, X, Z):
    """Solve S y = x for L right-hand sides at once (kd = 8): X, Z flat (N + 16) x L, row-major,
    column t of row 8 + i at X[(8 + i) L + t], so that the per-row work of all the columns is one
    vector operation: a single column's solve is bound by its scalar multiply-adds, not by the
    recurrence's latency (_solve8 already overlaps the off-chain products), so SIMD lanes are what
    can gain. Per column these are the very operations of _solve8 in the same order (the same
    result to the bit). X's first and last 8 rows and Z's first 8 are zero (Z: the forward pass's
    unscaled values). Unsigned indices: numba then emits no negative-index wraparound, and LLVM
    vectorises the lane loop (L at run time; with a constant L it unrolls it and leaves it scalar)."""
    N = inv2.shape[0]
    L = np.uint64(X.shape[0] // (N + 16))
    L2, L3, L4, L5 = np.uint64(2) * L, np.uint64(3) * L, np.uint64(4) * L, np.uint64(5) * L
    L6, L7, L8 = np.uint64(6) * L, np.uint64(7) * L, np.uint64(8) * L
    for j in range(N):  # (I + V^T) z = b; y = z / d^2
        r = j + 8
        r8, r7, r6, r5 = Rp[r - 8, 8], Rp[r - 7, 7], Rp[r - 6, 6], Rp[r - 5, 5]
        r4, r3, r2, r1 = Rp[r - 4, 4], Rp[r - 3, 3], Rp[r - 2, 2], Rp[r - 1, 1]
        w = inv2[j]
        o = np.uint64(j) * L
        for t in range(L):
            s = X[o + L8 + t] - (r8 * Z[o + t] + r7 * Z[o + L + t] + r6 * Z[o + L2 + t] + r5 * Z[o + L3 + t]
                                 + r4 * Z[o + L4 + t] + r3 * Z[o + L5 + t] + r2 * Z[o + L6 + t])
            s -= r1 * Z[o + L7 + t]
            Z[o + L8 + t] = s
            X[o + L8 + t] = s * w
    for i in range(N - 1, -1, -1):  # (I + V) x = y
        r = i + 8
        r8, r7, r6, r5 = Rp[r, 8], Rp[r, 7], Rp[r, 6], Rp[r, 5]
        r4, r3, r2, r1 = Rp[r, 4], Rp[r, 3], Rp[r, 2], Rp[r, 1]
        o = np.uint64(r) * L
        for t in range(L):
            s = X[o + t] - (r8 * X[o + L8 + t] + r7 * X[o + L7 + t] + r6 * X[o + L6 + t] + r5 * X[o + L5 + t]
                            + r4 * X[o + L4 + t] + r3 * X[o + L3 + t] + r2 * X[o + L2 + t])
            s -= r1 * X[o + L + t]
            X[o + t] = s


@njit(cache=True)
def _record(step, vec, cs, ct, up_dofs, rec):
    q, strip, ref_s = vec[0], ct[0], ct[3]
    for j in range(strip.shape[0]):
        rec[0][step - 1, j] = cs[6][j]
        rec[1][step - 1, j] = ref_s[j] + q[strip[j]]
    for j in range(up_dofs.shape[0]):
        rec[2][step - 1, j] = q[up_dofs[j]]


@njit(cache=True)
def run_batch_steps(first, count, band, cases, last, status, done, solves, shared):
    """Steps first .. first + count - 1 of every case c of the batch still running (status OK,
    step <= last[c]), in lock-step: per step each case's placement and predictor, the K and D
    products of all at once, each one's Newton start, the first back-substitution of all at once
    (``solve_many``), then each one's Newton (a case needing another iteration solves alone), update
    and records (rec[.][step - 1]). ``cases[c]``: (p, vec, f0, ct, cw, cs, dr, ds, st, up_dofs, work,
    rec) with vec[7], vec[8] and work[4] rows of shared = (QP, VP, C, X, Z), X and Z (N + 16, k)
    zero-padded for ``solve_many``. A failed case stops (status, done = its last good step); the
    others go on."""
    QP, VP, C, X, Z = shared
    Rp, inv2 = band[0], band[1]
    N = C.shape[1]
    k = len(cases)
    rows = np.empty(k, np.int64)
    for step in range(first, first + count):
        n = 0
        for c in range(k):
            if status[c] == OK and step <= last[c]:
                rows[n] = c
                n += 1
        if n == 0:
            return
        live = rows[:n]
        for c in live:
            p, vec, f0, ct, cw, cs, dr, ds, st, up_dofs, work, rec = cases[c]
            place(step * p[P_H], ct, cw, cs, Rp, inv2)
            predict_vectors(p, vec, f0, work[4])
        products_many(band, QP, VP, C, live)
        lanes = n > 1 and Rp.shape[1] == KD_FIXED + 1
        for t in range(n):
            p, vec, f0, ct, cw, cs, dr, ds, st, up_dofs, work, rec = cases[live[t]]
            newton_rhs(p, vec, work[4], ct, cs, dr, ds, st, work)
            if lanes:
                xt = work[2]
                for i in range(N):  # explicit loops: numba's strided slice assignment is slower
                    X[8 + i, t] = xt[i]
            else:
                band_solve(Rp, inv2, work[2])
        if lanes:
            if n < k:
                X[8:N + 8, n:] = 0.0  # finished cases' lanes: zeros stay zeros (no growth, no denormals)
            solve_many(Rp, inv2, X.ravel(), Z.ravel())
            for t in range(n):
                xt = cases[live[t]][10][2]
                for i in range(N):
                    xt[i] = X[8 + i, t]
        for c in live:
            p, vec, f0, ct, cw, cs, dr, ds, st, up_dofs, work, rec = cases[c]
            it = newton_solved(p, vec, band, work[4], ct, cs, dr, ds, st, work)
            if it < 0:
                status[c] = NEWTON_FAILED
                continue
            solves[c] += it
            if not _update(p, vec[0], vec[1], vec[2], vec[3], vec[4], vec[5], vec[6]):
                status[c] = NOT_FINITE
                continue
            _record(step, vec, cs, ct, up_dofs, rec)
            done[c] = step
