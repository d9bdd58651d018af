"""The fast solver's time step in compiled code (numba): predictor, non-linear forces, low-rank
(Woodbury) Newton correction and the banded back-substitution, for many steps per call.

Per step t_n -> t_n+1 (generalized-alpha: ``pantocat.laws.alpha_predict`` / ``alpha_correct``, with
the constants of ``laws.alpha_coefficients`` in ``Params``): the
strips are placed at t_n+1 (``elements.place``), q*, v*, a* predicted from t_n, and Newton solves
S x + K q* + D v* - f - f_nl(x) = 0 for the accelerations x at t_n+1, S = M + gamma' D + beta' K
factorised once; the tangent of the contacts and slack droppers enters as a low-rank correction
W diag(kappa) W^T of S (``low_rank_correction``), so an iteration costs one back-substitution.
The data are ``records.Kernel``; ``tests/solver/test_fast_kernel.py`` checks the step against a
numpy stepper of the same algorithm, written apart (``tests/solver/fast_reference.py``).
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .banded import products, solve
from .elements import nonlinear, place, term_at, term_axpy, terms

OK, NEWTON_FAILED, NOT_FINITE = 0, 1, 2
MAX_NEWTON = 12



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
                    A[a, b] += kd[a] * val[a, k] * term_at(src, b, j, cs, ds)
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
            term_axpy(src, b, g[b], xt, cs, ds)
    return g




@njit(cache=True)
def predict_vectors(p, s, f0, c):
    """q*, v*, a* from t_n (one branch-free pass); c = -f, the products to come. ``laws.alpha_predict``
    written out: calling it here measured 1.3-1.6x slower, the loop no longer vectorised
    (tests/test_laws.py binds the two)."""
    h, s_acc, s_a, c1, c2, h1g, hg = p.h, p.s_acc, p.s_a, p.c1, p.c2, p.h1g, p.hg
    q, v, a, acc, qs, vs, a_star = s.q, s.v, s.a, s.acc, s.qs, s.vs, s.a_star
    for i in range(q.shape[0]):
        ast = acc[i] * s_acc - s_a * a[i]
        a_star[i] = ast
        qs[i] = a[i] * c1 + q[i] + h * v[i] + c2 * ast
        vs[i] = a[i] * h1g + v[i] + hg * ast
        c[i] = -f0[i]


@njit(cache=True)
def _nonlinear_residual(f, f_new, idx, g, val, cs, dr, st):
    """max |f - f_new + W g| (the Newton residual, nonzero only on the non-linear elements'
    coordinates); leaves f zero there (f is zero everywhere else)."""
    for a in range(g.shape[0]):
        for k in range(5):
            if idx[a, k] >= 0:
                f[idx[a, k]] += g[a] * val[a, k]
    largest = 0.0
    for group in (dr.top.ravel(), dr.bottom.ravel(), st.i, st.j):
        for j in group:
            if j >= 0:
                largest = max(largest, abs(f[j] - f_new[j]))
    dofs, zdofs = cs.dofs, cs.zdofs
    for c in range(dofs.shape[0]):
        for k in range(5):
            j = dofs[c, k]
            largest = max(largest, abs(f[j] - f_new[j]))
        for k in range(zdofs.shape[1]):  # 3D: a horn's lateral force
            j = zdofs[c, k]
            largest = max(largest, abs(f[j] - f_new[j]))
    for group in (dr.top.ravel(), dr.bottom.ravel(), st.i, st.j):
        for j in group:
            if j >= 0:
                f[j] = 0.0
    for c in range(dofs.shape[0]):
        for k in range(5):
            f[dofs[c, k]] = 0.0
        for k in range(zdofs.shape[1]):
            f[zdofs[c, k]] = 0.0
    return largest


@njit(cache=True)
def newton(k, c):
    """The accelerations at t_n+1 into ``state.acc``, from the predictor's c = K q* + D v* - f;
    returns the number of back-substitutions, or -1 if Newton did not converge. The non-linear
    force vectors (``work.f``, ``work.f_new``) are zero outside the non-linear elements'
    coordinates on entry and are left so."""
    p, s, band, w = k.params, k.state, k.band, k.work
    cs, dr, ds, st = k.contacts, k.droppers, k.dropper_state, k.stops
    rows, inv2 = band.rows, band.inv2
    f, f_new, xt, x = w.f, w.f_new, w.xt, w.x
    N = x.shape[0]
    x[:] = s.acc
    nonlinear(p, s.qs, s.vs, x, k.strips, cs, dr, ds, st, f)
    for it in range(MAX_NEWTON):
        for i in range(N):
            xt[i] = f[i] - c[i]
        solve(band, xt, w.r, w.u)
        idx, val, kd, src = terms(p, cs, dr, ds, rows, inv2)
        g = low_rank_correction(x, xt, idx, val, kd, src, cs, ds)
        x, xt = xt, x  # the new iterate; the old one's buffer is free
        nonlinear(p, s.qs, s.vs, x, k.strips, cs, dr, ds, st, f_new)
        # the residual S x + c - f(x) without a product with S: S x = f - c + W g
        largest = _nonlinear_residual(f, f_new, idx, g, val, cs, dr, st)
        f, f_new = f_new, f
        if largest <= p.tol:
            s.acc[:] = x
            _nonlinear_residual(f, f, idx, g[:0], val, cs, dr, st)  # zero f for the next step
            return it + 1
    return -1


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
def _update(p, s):
    """The state at t_n+1 from its accelerations (``laws.alpha_correct`` written out, as in
    predict_vectors); False if they are no longer finite."""
    ca, bq, gv = p.ca, p.bq, p.gv
    q, v, a, acc, qs, vs, a_star = s.q, s.v, s.a, s.acc, s.qs, s.vs, s.a_star
    for i in range(q.shape[0]):
        x = acc[i]
        a[i] = a_star[i] + ca * x
        q[i] = qs[i] + bq * x
        v[i] = vs[i] + gv * x
    return _finite(acc)


@njit(cache=True)
def _update_predict(p, s, f0, c):
    """_update, then predict_vectors for the next step, in one pass: the state just written is
    not read back from memory (the same operations in the same order: the same result to the bit)."""
    h, s_acc, s_a, c1, c2, h1g, hg = p.h, p.s_acc, p.s_a, p.c1, p.c2, p.h1g, p.hg
    ca, bq, gv = p.ca, p.bq, p.gv
    q, v, a, acc, qs, vs, a_star = s.q, s.v, s.a, s.acc, s.qs, s.vs, s.a_star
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
def run_steps(first, count, k, rec):
    """Steps first .. first + count - 1 (step n ends at t = n h) of the kernel ``k``; records
    contact force, strip height and support heights per step into ``rec`` (row = step - first).
    Returns (status, steps done, back-substitutions)."""
    p, s, band, c = k.params, k.state, k.band, k.work.c
    strip, ref_s, up_dofs = k.strips.dof, k.strips.reference, k.uplift_dofs
    solves = 0
    for n in range(count):
        t = (first + n) * p.h
        place(t, k.strips, k.wire, k.contacts, band.rows, band.inv2)
        if n == 0:  # later steps' predictors ran fused with the update before them
            predict_vectors(p, s, k.f0, c)
        products(band, s.qp, s.vp, c)
        it = newton(k, c)
        if it < 0:
            return NEWTON_FAILED, n, solves
        solves += it
        # the last step of a call updates only: callers may read or change the state in between
        finite = _update_predict(p, s, k.f0, c) if n + 1 < count else _update(p, s)
        if not finite:
            return NOT_FINITE, n, solves
        for j in range(strip.shape[0]):
            rec.force[n, j] = k.contacts.force[j]
            rec.height[n, j] = ref_s[j] + s.q[strip[j]]
        for j in range(up_dofs.shape[0]):
            rec.uplift[n, j] = s.q[up_dofs[j]]
        if k.contacts.zdofs.shape[1]:
            for j in range(strip.shape[0]):
                rec.lateral[n, j, 0] = k.contacts.u[j]
                rec.lateral[n, j, 1] = k.contacts.zone[j]
                rec.lateral[n, j, 2] = k.contacts.lateral_force[j]
    return OK, count, solves

