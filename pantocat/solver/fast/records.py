"""The compiled step's data as named records (``collections.namedtuple``: numba compiles their
attribute access to the same loads as a positional tuple's), and how they are built from the
model and the integrator. Arrays are shared with the caller: the kernel steps them in place.
"""
from __future__ import annotations

from collections import namedtuple

import numpy as np
from scipy import sparse

from .banded import KD_FIXED, LANE_PAD, NO_LANES, Band, Lanes, band_rows, factor_rows, half_band, lane_band

# the time step, generalized-alpha's update constants (laws.alpha_coefficients), the Newton
# tolerance (N) and the contact law
Params = namedtuple("Params", "h s_acc s_a c1 c2 h1g hg ca bq gv tol k e c")
# q, v, a (algorithmic), acc at t_n; q*, v*, a* of the step (q*, v*: views into qp, vp, padded for
# the band products)
State = namedtuple("State", "q v a acc qs vs a_star qp vp")
# per strip: its coordinate (any, where w0 = 0), start position x0 (m), speed (m/s), reference
# height, weight w0 (1: a coordinate of the model, 0: moved from outside) and that outside
# (height, velocity); in 3D its head across the track (length, crown, bow width or NaN: no horns,
# horn drop; pantograph.head3d.HeadProfile) and its centre line (offset, sway amplitude, frequency;
# config.three_d.LateralInput)
Strips = namedtuple("Strips", "dof x0 speed reference w0 ext head lateral")
# the contact wire: node x, element chords, each element's (y0, y0', y1, y1') coordinates and
# their reference values; in 3D the same of its lateral field (z0, z0', z1, z1'; planar: no columns)
Wire = namedtuple("Wire", "node_x chord dofs reference zdofs zreference")
# per contact: its five coordinates, their S^-1 columns, its element (-1: none yet), weights w,
# the reference part of the gap, each column's window, force F (N), tangent kappa, the row of
# ``columns`` holding each coordinate's column
# in 3D also the lateral field under it: coordinates, shape functions, reference z, the centre
# line (z, z') now; where the wire runs on the head u (m), zone, lateral force on the wire (N)
Contacts = namedtuple("Contacts", "dofs columns element weights wire_reference window force kappa slot "
                                  "zdofs zweights zreference centre u zone lateral_force")
# u = sum over fields of direction (q_top - q_bottom) - u0 (per dropper and field: planar one field)
Droppers = namedtuple("Droppers", "top bottom k c u0 direction")
# per dropper: slack now, its column known, S^-1 (e_top - e_bottom), that column's window
DropperState = namedtuple("DropperState", "slack known column window")
Stops = namedtuple("Stops", "i j k limit side")                # j = -1: ground
Work = namedtuple("Work", "f f_new xt x c r u")  # r, u: banded.lane_solve's (empty without lanes)
# per step: (steps, strips/supports); lateral (steps, strips, 3): u, zone, lateral force (3D)
Records = namedtuple("Records", "force height uplift lateral")
Kernel = namedtuple("Kernel", "params state band f0 strips wire contacts droppers dropper_state stops "
                              "uplift_dofs work")

_ints = lambda a: np.asarray(a, dtype=np.int64)  # noqa: E731


def params(integ, law) -> Params:
    return Params(integ.h, *integ.coefficients, integ.tol, law.stiffness, law.exponent, law.damping)


def kernel(integ, model, strips: list) -> Kernel:
    """The records of ``integ`` (``integrator.Integrator``) on ``model`` with these strips
    (``StripOnWire``), the state zero."""
    N = model.size
    kd = _bandwidth(model.K + model.D)
    none = np.zeros((0, 0))
    if integ.lanes is not None:  # two lanes (model3d): banded.lane_solve, lane_products
        kd = LANE_PAD
        band = Band(*factor_rows(integ.lu.factor), none, none, _lanes(integ, model))
    elif kd <= KD_FIXED:  # symmetric half bands (banded.sym_products8), padded to 8
        kd = KD_FIXED
        band = Band(*factor_rows(integ.lu.factor), half_band(model.K, model.D), none, NO_LANES)
    else:
        band = Band(*factor_rows(integ.lu.factor), band_rows(model.K, kd), band_rows(model.D, kd), NO_LANES)
    n_work = N if integ.lanes is not None else 0
    qp, vp = np.zeros(N + 2 * kd), np.zeros(N + 2 * kd)  # q*, v* padded for the band products
    state = State(np.zeros(N), np.zeros(N), np.zeros(N), np.zeros(N), qp[kd:kd + N], vp[kd:kd + N], np.zeros(N),
                  qp, vp)  # at rest: integrator.start sets it
    st, wire, cs = _contacts(integ, model, strips)
    dr, ds = _droppers(model)
    return Kernel(params(integ, integ.cfg.contact), state, band, np.ascontiguousarray(model.f, dtype=float), st, wire,
                  cs, dr, ds, _stops(model), _ints(model.uplift_dofs),
                  Work(*(np.zeros(N) for _ in range(5)), np.zeros(n_work), np.zeros(n_work)))


def _lanes(integ, model) -> Lanes:
    """The two lanes' factors, the entries between them (of S, K and D) and K, D within them."""
    lf = integ.lanes
    S = lf.cross
    pattern = sparse.coo_matrix(abs(S) + abs(model.K) + abs(model.D))
    keep = (pattern.col - pattern.row) % 2 == 1
    i, j = _ints(pattern.row[keep]), _ints(pattern.col[keep])
    value = lambda A: np.asarray(sparse.csr_matrix(A)[i, j], dtype=float).ravel() if i.size else np.zeros(0)  # noqa: E731
    (r0, v0), (r1, v1) = (factor_rows(f.factor) for f in lf.factors)
    return Lanes(r0, v0, r1, v1, i, j, value(S), value(model.K), value(model.D), int(lf.sweeps),
                 lane_band(model.K, model.D))


def _contacts(integ, model, strips: list) -> tuple[Strips, Wire, Contacts]:
    n_c, N = len(strips), model.size
    cw = model.cw
    n_el = len(cw.node_x) - 1
    elem = np.array([model.cw_dofs(e) for e in range(n_el)], dtype=np.int64)
    chord = np.asarray(cw.chords(), dtype=float)  # each element's, as segment_at gives it
    lateral = getattr(model, "lateral", False)
    zel = (np.array([model.cw_z_dofs(e) for e in range(n_el)], dtype=np.int64) if lateral
           else np.zeros((n_el, 0), dtype=np.int64))
    wire = Wire(np.asarray(cw.node_x, dtype=float), chord, elem, np.ascontiguousarray(model.reference[elem]),
                zel, np.ascontiguousarray(model.reference[zel]))
    dof = np.array([s.dof for s in strips], dtype=np.int64)
    external = np.array([s.dof < 0 for s in strips], dtype=bool)
    dof[external] = 0  # any coordinate: its weight is 0
    st = Strips(dof, np.array([s.x0 for s in strips], dtype=float), float(integ.cfg.speed),
                np.array([0.0 if s.dof < 0 else s.reference for s in strips]), np.where(external, 0.0, 1.0),
                np.zeros((n_c, 2)), np.array([_head(s.head) for s in strips]).reshape(n_c, 4),
                np.array([_centre(s.lateral) for s in strips]).reshape(n_c, 3))
    dofs = np.zeros((n_c, 5), dtype=np.int64)
    dofs[:, 0] = dof
    cols = np.zeros((n_c, 5, N))
    win = np.zeros((n_c, 5, 2), dtype=np.int64)  # per row of cols: where it is not zero
    for c, j in enumerate(dof):
        if not external[c]:
            cols[c, 0] = integ.column(int(j))
            nz = np.flatnonzero(cols[c, 0])
            win[c, 0] = (nz[0], nz[-1] + 1) if nz.size else (0, 0)
    slot = np.tile(np.arange(5, dtype=np.int64), (n_c, 1))  # row of cols holding each coordinate's column
    nz = zel.shape[1]
    cs = Contacts(dofs, cols, np.full(n_c, -1, dtype=np.int64), np.zeros((n_c, 5)), np.zeros(n_c), win,
                  np.zeros(n_c), np.zeros(n_c), slot, np.zeros((n_c, nz), dtype=np.int64), np.zeros((n_c, nz)),
                  np.zeros(n_c), np.zeros((n_c, 2)), np.zeros(n_c), np.zeros(n_c, dtype=np.int64), np.zeros(n_c))
    return st, wire, cs


def _head(head) -> tuple[float, float, float, float]:
    """A strip's ``HeadProfile`` as the compiled ``elements.head_surface`` reads it (None: flat)."""
    if head is None:
        return (np.inf, 0.0, np.nan, 0.0)
    return (head.length, head.crown, np.nan if head.bow_width is None else head.bow_width, head.horn_drop)


def _centre(lateral) -> tuple[float, float, float]:
    """A pantograph's ``LateralInput`` as ``elements.centre_line`` reads it (None: centred)."""
    return (0.0, 0.0, 0.0) if lateral is None else (lateral.offset, lateral.amplitude, lateral.frequency)


def _droppers(model) -> tuple[Droppers, DropperState]:
    d = model.droppers
    if d is None:
        dr = Droppers(_ints([]).reshape(0, 1), _ints([]).reshape(0, 1), np.zeros(0), np.zeros(0), np.zeros(0),
                      np.zeros((0, 1)))
    else:  # planar: one field, direction +1 (u = q_i - q_j - u0)
        i, j = (np.ascontiguousarray(_ints(a).reshape(len(d.k), -1)) for a in (d.i, d.j))
        n = np.ones(i.shape) if getattr(d, "direction", None) is None else np.asarray(d.direction, dtype=float)
        dr = Droppers(i, j, *(np.asarray(a, dtype=float) for a in (d.k, d.c, d.u0)), np.ascontiguousarray(n))
    n_d = len(dr.top)
    return dr, DropperState(np.zeros(n_d, dtype=np.bool_), np.zeros(n_d, dtype=np.bool_), np.zeros((n_d, model.size)),
                            np.zeros((n_d, 2), dtype=np.int64))


def _stops(model) -> Stops:
    if model.stops is None:
        return Stops(_ints([]), _ints([]), np.zeros(0), np.zeros(0), np.zeros(0))
    i, j, k, limit, side = model.stops
    return Stops(_ints(i), _ints(j), *(np.asarray(a, dtype=float) for a in (k, limit, side)))


def records(steps: int, n_strips: int, n_supports: int) -> Records:
    return Records(np.empty((steps, n_strips)), np.empty((steps, n_strips)), np.empty((steps, n_supports)),
                   np.zeros((steps, n_strips, 3)))


def _bandwidth(A: sparse.spmatrix) -> int:
    P = sparse.coo_matrix(A)
    return int(np.max(np.abs(P.col - P.row))) if P.nnz else 0
