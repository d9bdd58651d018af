"""The fast solver's non-linear elements in compiled code (numba): where each strip is on the
contact wire, and the forces the linear matrices do not hold — slack droppers, bump stops, contacts
— with the terms of their tangent that enter Newton as a low-rank correction of S.

Each law is ``pantocat.laws``'s, compiled here: the tension-only dropper (its taut spring is in K
and D; where slack the difference to the law is added), the bump stop and the penalty contact with
its tangent. The records they work on are ``records.py``'s: per contact its five coordinates
(strip, then the CW element's y0, y0', y1, y1') and their columns of S^-1, kept while the strip
stays in the element (the shared node's columns carried over to the next element by relabelling
rows, ``slot``); per dropper S^-1 (e_top - e_bottom), solved when it first goes slack; each column
only where it is not negligible (``banded.column_solve``: a window, ``window``).

A strip is either a coordinate of the model (weight w0 = 1: the lumped chain's head) or moves as
given from outside (w0 = 0, its height and velocity in ``Strips.ext``, set before each step: the
co-simulation with an Exudyn pantograph, ``solver/fast_cosim.py``).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from ... import laws
from .banded import column_solve

_penalty_contact = njit(cache=True)(laws.penalty_contact)
_tension_only = njit(cache=True)(laws.tension_only)
_bump_stop = njit(cache=True)(laws.bump_stop)
ON_STRIP, ON_HORN, OFF_BOW = 0, 1, 2  # pantograph.head3d's zones


@njit(cache=True)
def head_surface(head, u):
    """``pantograph.head3d.HeadProfile.surface`` compiled: (height, slope, zone) at ``u`` of the head
    (length, crown, bow width or NaN, horn drop) (tests/solver/test_fast3d.py binds the two)."""
    length, crown, bow, drop = head[0], head[1], head[2], head[3]
    half = length / 2
    a = abs(u)
    if a <= half:
        if crown == 0.0:
            return 0.0, 0.0, ON_STRIP
        r = u / half
        return -crown * r * r, -2.0 * crown * r / half, ON_STRIP
    if math.isnan(bow) or a > bow / 2:
        return -crown, 0.0, OFF_BOW
    slope = drop / (bow / 2 - half)
    return -crown - slope * (a - half), (-slope if u > 0 else slope), ON_HORN


@njit(cache=True)
def centre_line(lateral, t):
    """``config.three_d.LateralInput.at`` and ``rate`` compiled: the pantograph's centre line (m)
    and its lateral velocity at t, from (offset, amplitude, frequency) (bound by the same test)."""
    offset, amplitude, frequency = lateral[0], lateral[1], lateral[2]
    if amplitude == 0.0:
        return offset, 0.0
    w = 2.0 * math.pi * frequency
    return offset + amplitude * math.sin(2.0 * math.pi * frequency * t), amplitude * w * math.cos(w * t)


@njit(cache=True)
def _new_element(c, e, wire, cs, rows, inv2):
    """Contact c enters CW element e: its coordinates, and their S^-1 columns (the shared node's
    kept where the previous element has it: its rows are relabelled, not copied)."""
    elem_dofs = wire.dofs
    dofs, cols, seg, win, slot = cs.dofs, cs.columns, cs.element, cs.window, cs.slot
    used = np.zeros(5, np.bool_)
    used[0] = True  # row 0: the strip's own column
    new = np.full(5, -1, np.int64)
    new[0] = 0
    for p in range(1, 5):
        j = elem_dofs[e, p - 1]
        if seg[c] >= 0:
            for o in range(1, 5):
                if dofs[c, o] == j:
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
            win[c, r, 0], win[c, r, 1] = column_solve(rows, inv2, cols[c, r], j, j)
    for p in range(1, 5):
        dofs[c, p] = elem_dofs[e, p - 1]
        slot[c, p] = new[p]
    seg[c] = e


@njit(cache=True)
def place(t, strips, wire, cs, rows, inv2):
    """Put every strip at x0 + v t: its element (and the S^-1 columns of its coordinates), its
    weights w = (w0, -N0, -N1, -N2, -N3) and the reference part of the gap."""
    node_x, chord, ref = wire.node_x, wire.chord, wire.reference
    seg, w, ref_w = cs.element, cs.weights, cs.wire_reference
    n_el = chord.shape[0]
    for c in range(strips.dof.shape[0]):
        x = strips.x0[c] + strips.speed * t
        e = seg[c]
        if not (0 <= e < n_el and node_x[e] <= x < node_x[e + 1]):
            e = np.searchsorted(node_x, x, side="right") - 1
            e = min(max(e, 0), n_el - 1)
            _new_element(c, e, wire, cs, rows, inv2)
        xi = (x - node_x[e]) / (node_x[e + 1] - node_x[e])
        ln = chord[e]
        x2, x3 = xi * xi, xi * xi * xi  # catenary/cable2d.hermite, written out
        s0, s1, s2, s3 = 1 - 3 * x2 + 2 * x3, ln * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, ln * (-x2 + x3)
        w[c, 0], w[c, 1], w[c, 2], w[c, 3], w[c, 4] = strips.w0[c], -s0, -s1, -s2, -s3
        ref_w[c] = s0 * ref[e, 0] + s1 * ref[e, 1] + s2 * ref[e, 2] + s3 * ref[e, 3]
        if wire.zdofs.shape[1]:  # 3D: the lateral field under the strip, the centre line at t
            zr = wire.zreference
            cs.zdofs[c, :] = wire.zdofs[e]
            cs.zweights[c, 0], cs.zweights[c, 1], cs.zweights[c, 2], cs.zweights[c, 3] = s0, s1, s2, s3
            cs.zreference[c] = s0 * zr[e, 0] + s1 * zr[e, 1] + s2 * zr[e, 2] + s3 * zr[e, 3]
            cs.centre[c, 0], cs.centre[c, 1] = centre_line(strips.lateral[c], t)


@njit(cache=True)
def _droppers(p, qs, vs, x, dr, slack, out):
    """Slack droppers: the taut spring that K and D hold, minus the tension-only law, taken out."""
    bq, gv = p.bq, p.gv
    top, bottom, n = dr.top, dr.bottom, dr.direction
    for d in range(top.shape[0]):
        u = 0.0  # planar: one field, n = 1 (0 + 1 (a - b) is a - b to the bit)
        for f in range(top.shape[1]):
            i, j = top[d, f], bottom[d, f]
            u += n[d, f] * ((qs[i] + bq * x[i]) - (qs[j] + bq * x[j]))
        u -= dr.u0[d]
        slack[d] = u <= 0.0  # where the law leaves the taut spring
        if u <= 0.0:
            k, c = dr.k[d], dr.c[d]
            rate = 0.0
            if c != 0.0:
                for f in range(top.shape[1]):
                    i, j = top[d, f], bottom[d, f]
                    rate += n[d, f] * ((vs[i] + gv * x[i]) - (vs[j] + gv * x[j]))
            fs = (k * u + c * rate) - _tension_only(k, c, u, rate)
            for f in range(top.shape[1]):
                out[top[d, f]] += fs * n[d, f]  # a dropper's ends are distinct coordinates
                out[bottom[d, f]] -= fs * n[d, f]


@njit(cache=True)
def nonlinear(p, qs, vs, x, strips, cs, dr, ds, st, out):
    """Add the slack droppers' corrections, the bump stops and the contact forces at
    q = q* + bq x, v = v* + gv x to ``out``; marks the slack droppers, keeps contact F and kappa."""
    bq, gv = p.bq, p.gv
    _droppers(p, qs, vs, x, dr, ds.slack, out)
    for s in range(st.i.shape[0]):
        i, j = st.i[s], st.j[s]
        u = qs[i] + bq * x[i] - ((qs[j] + bq * x[j]) if j >= 0 else 0.0)
        fs = _bump_stop(st.k[s], u, st.limit[s], st.side[s])
        out[i] -= fs
        if j >= 0:
            out[j] += fs
    dofs, w, ref_w = cs.dofs, cs.weights, cs.wire_reference
    ref_s, ext = strips.reference, strips.ext
    for c in range(dofs.shape[0]):
        wx, wq, wv = 0.0, ext[c, 0], ext[c, 1]
        for k in range(5):
            j = dofs[c, k]
            wx += w[c, k] * x[j]
            wq += w[c, k] * qs[j]
            wv += w[c, k] * vs[j]
        gap = ref_s[c] - ref_w[c] + wq + bq * wx
        if cs.zdofs.shape[1]:
            f = _on_head(p, c, gap, wv + gv * wx, qs, vs, x, strips, cs, out)
        else:
            f, dfdg = _penalty_contact(p.k, p.e, p.c, gap, wv + gv * wx)
            cs.force[c] = f
            cs.kappa[c] = dfdg * bq + p.c * gv if f > 0.0 else 0.0
        for k in range(5):
            out[dofs[c, k]] -= f * w[c, k]


@njit(cache=True)
def _on_head(p, c, gap, rate, qs, vs, x, strips, cs, out):
    """Contact c on a head with a width (3D), as ``contact.moving_contact.MovingContact.state``:
    the wire at u = z_w - z_c on the surface h(u), h'(u); the normal force along the surface normal,
    its vertical part returned (and kept with its tangent), its lateral part (a horn) added on the
    wire's lateral field. The lateral position enters at the current iterate, its tangent not."""
    bq, gv = p.bq, p.gv
    zw, vzw = cs.zreference[c], 0.0
    for k in range(4):
        j = cs.zdofs[c, k]
        zw += cs.zweights[c, k] * (qs[j] + bq * x[j])
        vzw += cs.zweights[c, k] * (vs[j] + gv * x[j])
    u = zw - cs.centre[c, 0]
    h, dh, zone = head_surface(strips.head[c], u)
    cs.u[c], cs.zone[c] = u, zone
    f, kappa, lateral = 0.0, 0.0, 0.0
    if zone != OFF_BOW:
        norm = math.sqrt(1.0 + dh * dh)
        fn, dfdg = _penalty_contact(p.k, p.e, p.c, (gap + h) / norm, (rate + dh * (vzw - cs.centre[c, 1])) / norm)
        f, lateral = fn / norm, -fn * dh / norm
        kappa = (dfdg * bq + p.c * gv) / (norm * norm) if fn > 0.0 else 0.0
    cs.force[c], cs.kappa[c], cs.lateral_force[c] = f, kappa, lateral
    for k in range(4):
        out[cs.zdofs[c, k]] += lateral * cs.zweights[c, k]
    return f


@njit(cache=True)
def _dropper_column(d, dr, ds, rows, inv2):
    """S^-1 (e_top - e_bottom) of dropper d, solved the first time it is needed."""
    if not ds.known[d]:
        ud = ds.column
        lo, hi = ud.shape[1], 0
        for f in range(dr.top.shape[1]):
            i, j = dr.top[d, f], dr.bottom[d, f]
            ud[d, i], ud[d, j] = dr.direction[d, f], -dr.direction[d, f]
            lo, hi = min(lo, i, j), max(hi, i, j)
        ds.window[d, 0], ds.window[d, 1] = column_solve(rows, inv2, ud[d], lo, hi)
        ds.known[d] = True


@njit(cache=True)
def terms(p, cs, dr, ds, rows, inv2):
    """The force terms whose tangent is not in S, contacts first, then slack droppers: per term its
    coordinates, weights, kappa, and where its S^-1 w is (0: contact, 1: dropper; which)."""
    n_c = cs.dofs.shape[0]
    slack = ds.slack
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
        idx[c], val[c], kd[c], src[c, 1] = cs.dofs[c], cs.weights[c], cs.kappa[c], c
    t = n_c
    for d in range(slack.shape[0]):
        if slack[d]:
            nf = dr.top.shape[1]
            for f in range(nf):
                idx[t, f], idx[t, nf + f] = dr.top[d, f], dr.bottom[d, f]
                val[t, f], val[t, nf + f] = dr.direction[d, f], -dr.direction[d, f]
            kd[t] = -(dr.k[d] * p.bq + dr.c[d] * p.gv)  # the taut spring's tangent, taken out
            _dropper_column(d, dr, ds, rows, inv2)
            src[t, 0], src[t, 1] = 1, d
            t += 1
    return idx, val, kd, src


@njit(cache=True)
def term_at(src, b, j, cs, ds):
    """Entry j of term b's S^-1 w."""
    k = src[b, 1]
    if src[b, 0] == 1:
        return ds.column[k, j]
    cols, w, slot = cs.columns, cs.weights, cs.slot
    return (w[k, 0] * cols[k, 0, j] + w[k, 1] * cols[k, slot[k, 1], j] + w[k, 2] * cols[k, slot[k, 2], j]
            + w[k, 3] * cols[k, slot[k, 3], j] + w[k, 4] * cols[k, slot[k, 4], j])


@njit(cache=True)
def term_axpy(src, b, gb, xt, cs, ds):
    """xt += gb S^-1 w of term b, over the columns' windows only."""
    k = src[b, 1]
    if src[b, 0] == 1:
        ud, dwin = ds.column, ds.window
        for i in range(dwin[k, 0], dwin[k, 1]):
            xt[i] += gb * ud[k, i]
        return
    cols, w, win, slot = cs.columns, cs.weights, cs.window, cs.slot
    for p in range(5):
        r = slot[k, p]
        f = gb * w[k, p]
        if f != 0.0:
            for i in range(win[k, r, 0], win[k, r, 1]):
                xt[i] += f * cols[k, r, i]
