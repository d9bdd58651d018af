"""The fast solver (``solver: {mode: linear}``): the tensioned-beam catenary and lumped pantographs,
integrated by pantocat's own sparse generalized-alpha on scipy, for parametric studies.

Same equations as Exudyn's monolithic solver with ``wire_model: tensioned_beam`` (the wire
matrices are the very same, catenary/linearised.py; the static state is Exudyn's ANCF statics),
but with the vertical coordinates only and without a general solver's per-coordinate work: the
system is linear except for a few dozen one-sided springs (slack droppers, bump stops) and the
moving contacts. So the Newton matrix S = M + gamma' D + beta' K is factorised once, and each
iteration is one sparse back-substitution plus the non-linear forces of those few coordinates:

    x_{k+1} = S^-1 (f_nl(q(x_k), v(x_k)) - c),   x = acceleration at t_{n+1}

which is modified Newton with the exact Jacobian of the linear part; its residual after an
update is f_nl(x_k) - f_nl(x_{k+1}), the convergence measure. The time integrator is Arnold and
Bruls' generalized-alpha with Exudyn's parameters (or Newmark), forces at t_{n+1}.

tests/solver/test_linear.py compares it with the Exudyn run of the same model.
"""
from __future__ import annotations

import time as _time
from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy import sparse
from scipy.linalg import cho_solve_banded, cholesky_banded
from scipy.sparse.csgraph import reverse_cuthill_mckee
from scipy.sparse.linalg import splu

from ..catenary.builder import nodal_extras
from ..catenary.wire_point import hermite
from ..config.pantograph import LumpedPantograph
from ..config.simulation import SimulationConfig
from ..contact.moving_contact import contact_force
from ..pantograph.lumped import static_deflections
from .result import RunResult, StripSeries
from .start import divergence_error, static_start, static_tangents

_Y = np.array([1, 3])  # y and dy/ds among a cable node's four coordinates


@dataclass
class OneSided:
    """Springs that act on one side only: force on the coordinates -a (k u + c du/dt) for u = a.q - u0
    beyond a threshold; the linear part (if ``linear_part``) is in K and D, the rest is a correction."""

    i: np.ndarray         # coordinate of the first end
    j: np.ndarray         # coordinate of the second end (-1: ground)
    k: np.ndarray
    c: np.ndarray
    u0: np.ndarray        # u = q_i - q_j - u0


class LinearModel:
    """Matrices and non-linear elements of one simulation, vertical coordinates only."""

    def __init__(self, cfg: SimulationConfig, start):
        static = start.static
        h = static.handles
        cat = cfg.catenary
        tangents = static_tangents(static, start.state)
        wires = [w for w in (h.contact_wire, h.messenger_wire) if w is not None]
        cw_extras, mw_extras = nodal_extras(cat, static.geometry, static.form, h.contact_wire, h.messenger_wire)
        extras = {"contact_wire": cw_extras, "messenger_wire": mw_extras}
        self.offset, blocks_m, blocks_d, blocks_k, f, q0, ref = {}, [], [], [], [], [], []
        n = 0
        for w in wires:
            t = tangents[w.name]
            sel = (4 * np.arange(len(w.nodes))[:, None] + _Y[None, :]).ravel()
            ex = extras[w.name]
            self.offset[w.name] = n
            blocks_m.append(t.mass[sel][:, sel] + sparse.diags(np.repeat(ex.mass, 2) * np.tile([1.0, 0.0], len(w.nodes))))
            blocks_d.append(t.damping[sel][:, sel])
            blocks_k.append(t.stiffness[sel][:, sel])
            f.append(t.force_vector[sel] + ex.force[sel])
            q0.append(np.concatenate([start.state[nd] for nd in w.nodes])[sel])
            ref.append(np.array([static.mbs.GetNodeParameter(nd, 'referenceCoordinates') for nd in w.nodes])[:, _Y].ravel())
            n += len(sel)
        self.n_catenary = n
        self.reference = np.concatenate(ref)
        # pantographs: one coordinate per mass, head first
        self.pantographs = []
        m_p, rows, cols, kv, dv, fp, qp = [], [], [], [], [], [], []
        stops: list[tuple] = []
        for p, head in zip(cfg.pantographs, start.head_heights):
            model: LumpedPantograph = p.model
            dy = static_deflections(model, model.mean_contact_force(cfg.speed), cfg.speed)
            first = n + len(m_p)
            idx = list(range(first, first + len(model.masses)))
            for a, m in enumerate(model.masses):
                below = idx[a + 1] if a + 1 < len(idx) else -1
                rows.append(idx[a]), cols.append(below), kv.append(m.stiffness), dv.append(m.damping)
                if m.stop_up is not None:
                    stops += [(idx[a], below, m.stop_stiffness, m.stop_up, 1.0), (idx[a], below, m.stop_stiffness, -m.stop_down, -1.0)]
            m_p += [m.mass for m in model.masses]
            load = np.zeros(len(idx))
            load[-1] += model.static_uplift
            load[0] += model.aerodynamic_force(cfg.speed)
            fp += list(load)
            qp += list(dy)
            self.pantographs.append((p, idx, head - dy[0]))
        self.size = n + len(m_p)
        N = self.size

        def spring_matrix(i, j, k) -> sparse.csr_matrix:
            """Sum of k (e_i - e_j)(e_i - e_j)^T, j = -1 meaning ground."""
            i, j, k = np.asarray(i), np.asarray(j), np.asarray(k, dtype=float)
            g = j >= 0
            r = np.concatenate([i, j[g], i[g], j[g]])
            c = np.concatenate([i, j[g], j[g], i[g]])
            v = np.concatenate([k, k[g], -k[g], -k[g]])
            return sparse.csr_matrix((v, (r, c)), shape=(N, N))

        def pad(blocks) -> sparse.csr_matrix:
            return sparse.block_diag(blocks + [sparse.csr_matrix((N - n, N - n))], format="csr")

        M = pad(blocks_m) + sparse.diags(np.concatenate([np.zeros(n), m_p]))
        K, D = pad(blocks_k), pad(blocks_d)
        self.f = np.concatenate(f + [np.asarray(fp, dtype=float)])
        self.q0 = np.concatenate(q0 + [np.asarray(qp, dtype=float)])
        K = K + spring_matrix(rows, cols, kv)
        D = D + spring_matrix(rows, cols, dv)

        # supports: vertical springs to ground with their preload
        cw0 = self.offset["contact_wire"]
        geo = static.geometry
        sup_i, sup_k, sup_c = [], [], []
        for w, support, preload in ((h.contact_wire, cat.steady_arms, static.form.steady_arm_preloads),
                                    (h.messenger_wire, cat.messenger_supports, static.form.messenger_support_preloads)):
            if w is None:
                continue
            dofs = self.offset[w.name] + 2 * geo.support_nodes
            sup_i.append(dofs)
            sup_k.append(np.full(len(dofs), support.stiffness))
            sup_c.append(np.full(len(dofs), support.damping))
            self.f[dofs] += preload
        sup_i = np.concatenate(sup_i)
        K = K + spring_matrix(sup_i, -np.ones_like(sup_i), np.concatenate(sup_k))
        D = D + spring_matrix(sup_i, -np.ones_like(sup_i), np.concatenate(sup_c))
        self.uplift_dofs = cw0 + 2 * geo.support_nodes
        self.static_support_dy = start.static_support_dy

        # droppers: taut springs in K and D, u = length - free length; slack is a correction
        self.droppers = None
        if h.messenger_wire is not None:
            d = cat.droppers
            top = self.offset["messenger_wire"] + 2 * geo.dropper_nodes
            bot = cw0 + 2 * geo.dropper_nodes
            k = np.asarray(static.form.dropper_stiffness, dtype=float)
            c = np.full_like(k, d.damping)
            u0 = np.asarray(static.form.dropper_lengths, dtype=float) - (self.reference[top] - self.reference[bot])
            self.droppers = OneSided(top, bot, k, c, u0)
            K = K + spring_matrix(top, bot, k)
            D = D + spring_matrix(top, bot, c)
            np.add.at(self.f, top, k * u0)
            np.add.at(self.f, bot, -k * u0)
        self.stops = None
        if stops:
            s = np.array(stops, dtype=float)
            self.stops = (s[:, 0].astype(int), s[:, 1].astype(int), s[:, 2], s[:, 3], s[:, 4])
        self.M, self.K, self.D = M.tocsr(), K.tocsr(), D.tocsr()
        self.cw_nodes_x = h.contact_wire.node_x
        self.cw = h.contact_wire

    # -- non-linear forces --------------------------------------------------------------------
    def nonlinear(self, st: "State", contacts: list["Contact"], out: np.ndarray) -> None:
        """Add the one-sided corrections and the contact forces in state ``st`` to ``out``."""
        d = self.droppers
        self.slack = ()
        if d is not None:
            u = st.q(d.i) - st.q(d.j) - d.u0
            slack = u <= 0.0
            if slack.any():
                j = self.slack = np.flatnonzero(slack)
                # the taut spring in K, D pushes a slack dropper: take that force back out
                fs = d.k[j] * u[j] + d.c[j] * (st.v(d.i[j]) - st.v(d.j[j]))
                np.add.at(out, d.i[j], fs)
                np.add.at(out, d.j[j], -fs)
        if self.stops is not None:
            i, j, k, limit, side = self.stops
            u = st.q(i) - np.where(j >= 0, st.q(np.maximum(j, 0)), 0.0)
            over = (u - limit) * side > 0
            if over.any():
                fs = k[over] * (u[over] - limit[over])
                np.add.at(out, i[over], -fs)
                g = j[over] >= 0
                np.add.at(out, j[over][g], fs[g])
        for ct in contacts:
            ct.evaluate(st, out)


class State:
    """q = q* + bq x, v = v* + gv x (x: the accelerations Newton solves for), read only where the
    non-linear forces need it: a full vector costs more than the few dozen entries they use."""

    def __init__(self, q_star: np.ndarray, v_star: np.ndarray, x: np.ndarray, bq: float = 0.0, gv: float = 0.0):
        self.qs, self.vs, self.x, self.bq, self.gv = q_star, v_star, x, bq, gv

    def q(self, i):
        return self.qs[i] + self.bq * self.x[i]

    def v(self, i):
        return self.vs[i] + self.gv * self.x[i]


class Contact:
    """A strip on the contact wire: Hermite interpolation on the CW coordinates under it. The gap
    is g = w.q + const with w = e_strip - sum_k N_k e_wire_k; its force acts as -F w."""

    def __init__(self, model: LinearModel, law, strip_dof: int, strip_reference: float, x0: float, speed: float):
        self.model, self.law, self.dof, self.ref_s, self.x0, self.speed = model, law, strip_dof, strip_reference, x0, speed
        self.force = self.kappa = 0.0
        self.segment = -1
        self.columns = None  # S^-1 e_j for the coordinates in w (the solver fills it)

    def place(self, t: float) -> None:
        i, xi, length = self.model.cw.segment_at(self.x0 + self.speed * t)
        if i != self.segment:
            self.segment = i
            base = self.model.offset["contact_wire"] + 2 * i
            self.dofs = np.arange(base, base + 4)
            self.w_index = np.concatenate([[self.dof], self.dofs])
            self.ref_dofs = self.model.reference[self.dofs]
        self.shape = np.array(hermite(xi, length)[0])
        self.ref_w = float(self.shape @ self.ref_dofs)
        self.w_value = np.concatenate([[1.0], -self.shape])

    def state(self, st: State) -> tuple[float, float, float, float]:
        """(force N, tangent dF/dx, wire height m, strip height m)."""
        qw, vw = st.q(self.w_index), st.v(self.w_index)
        gap = self.ref_s - self.ref_w + float(self.w_value @ qw)
        f = contact_force(self.law, gap, float(self.w_value @ vw))
        kappa = 0.0
        if f > 0.0:
            law = self.law
            k = law.stiffness * (1.0 if law.exponent == 1.0 else law.exponent * gap ** (law.exponent - 1.0))
            kappa = k * st.bq + law.damping * st.gv
        ys = self.ref_s + qw[0]
        return f, kappa, ys - gap, ys

    def evaluate(self, st: State, out: np.ndarray) -> None:
        """Add -F w to ``out``; keep F and its tangent for Newton."""
        self.force, self.kappa = self.state(st)[:2]
        out[self.w_index] -= self.force * self.w_value


class BandedCholesky:
    """Solve S x = b for a sparse symmetric positive definite S: reverse Cuthill-McKee ordering
    (the droppers tie the two wires together node by node), then LAPACK's banded Cholesky. A
    back-substitution costs ~bandwidth x size flops, a few times less than a general sparse LU."""

    def __init__(self, S: sparse.spmatrix):
        S = sparse.csr_matrix(S)
        self.perm = reverse_cuthill_mckee(S, symmetric_mode=True)
        P = S[self.perm][:, self.perm].tocoo()
        self.bandwidth = int(np.max(np.abs(P.row - P.col)))
        ab = np.zeros((self.bandwidth + 1, S.shape[0]))
        upper = P.col >= P.row
        ab[self.bandwidth + P.row[upper] - P.col[upper], P.col[upper]] = P.data[upper]
        self.factor = cholesky_banded(ab, lower=False)
        self.inverse = np.empty_like(self.perm)
        self.inverse[self.perm] = np.arange(len(self.perm))

    def solve(self, b: np.ndarray) -> np.ndarray:
        return cho_solve_banded((self.factor, False), b[self.perm], check_finite=False)[self.inverse]


def _parameters(cfg: SimulationConfig) -> tuple[float, float, float, float]:
    """(alpha_m, alpha_f, beta, gamma) as Exudyn sets them."""
    s = cfg.solver
    if s.integrator == "newmark":
        return 0.0, 0.0, 0.25, 0.5
    r = s.spectral_radius
    am, af = (2 * r - 1) / (r + 1), r / (r + 1)
    gamma = 0.5 + af - am
    return am, af, 0.25 * (gamma + 0.5) ** 2, gamma


def run_linear(cfg: SimulationConfig, progress: Callable[[float, float], None] | None = None,
               solution_file=None, static=None) -> RunResult:
    """Run one simulation with the fast solver (no Exudyn solution file: nothing to replay)."""
    start = static_start(cfg, static)
    t1 = _time.perf_counter()
    model = LinearModel(cfg, start)
    contacts, series = [], []
    for p, idx, strip_ref in model.pantographs:
        for s in p.model.strips:
            contacts.append(Contact(model, cfg.contact, idx[0], strip_ref, p.start + s.x_offset, cfg.speed))
            series.append((p.name, s, [], []))
    h = cfg.solver.time_step
    am, af, beta, gamma = _parameters(cfg)
    ca = (1 - af) / (1 - am)
    bq, gv = h * h * beta * ca, h * gamma * ca
    lu = BandedCholesky(model.M + gv * model.D + bq * model.K)
    t_build = _time.perf_counter() - t1

    q, v = model.q0.copy(), np.zeros(model.size)
    for ct in contacts:
        ct.place(0.0)
    fnl = np.zeros(model.size)
    model.nonlinear(State(q, v, fnl), contacts, fnl)
    acc = splu(model.M.tocsc()).solve(model.f + fnl - model.K @ q - model.D @ v)
    a = acc.copy()
    steps = int(round(cfg.duration / h))
    lead = max(cfg.pantographs, key=lambda p: p.start)
    scale = max(max(p.model.mean_contact_force(cfg.speed) for p in cfg.pantographs), 1.0)
    tol = cfg.solver.newton_tolerance * scale
    times, uplift = [0.0], [q[model.uplift_dofs]]

    def record(st: State) -> None:
        for ct, (_, _, forces, heights) in zip(contacts, series):
            f, _, _, ys = ct.state(st)
            forces.append(f)
            heights.append(ys)

    record(State(q, v, acc))
    columns: dict[int, np.ndarray] = {}

    def column(j: int) -> np.ndarray:
        """S^-1 e_j, kept while a contact or a slack dropper is on coordinate j."""
        if j not in columns:
            if len(columns) > 16 * len(contacts) + 64:
                keep = {d for ct in contacts for d in ct.w_index}
                for old in [k for k in columns if k not in keep]:
                    del columns[old]
            e = np.zeros(model.size)
            e[j] = 1.0
            columns[j] = lu.solve(e)
        return columns[j]

    drop = model.droppers
    slack_u: dict[int, np.ndarray] = {}

    def tangent_terms() -> tuple[list, np.ndarray]:
        """Per force term whose tangent is not in S: (coordinates, weights w, kappa), and U = S^-1 W."""
        terms, cols = [], []
        for ct in contacts:
            terms.append((ct.w_index, ct.w_value, ct.kappa))
            cols.append(ct.w_value @ ct.columns)
        for j in model.slack:  # S holds the taut dropper: a slack one takes its stiffness out
            if j not in slack_u:
                slack_u[j] = column(drop.i[j]) - column(drop.j[j])
            terms.append((np.array([drop.i[j], drop.j[j]]), np.array([1.0, -1.0]), -(drop.k[j] * bq + drop.c[j] * gv)))
            cols.append(slack_u[j])
        return terms, np.column_stack(cols)

    KD = sparse.hstack([model.K, model.D]).tocsr()  # one product per step for K q* + D v*
    qv = np.empty(2 * model.size)
    iterations = 0
    every = max(1, int(0.02 / h))
    c1, c2 = h * h * (0.5 - beta), h * h * beta
    t0 = _time.perf_counter()
    for step in range(1, steps + 1):
        t = step * h
        for ct in contacts:
            seg = ct.segment
            ct.place(t)
            if ct.segment != seg or ct.columns is None:
                ct.columns = np.vstack([column(j) for j in ct.w_index])
        a_star = (af * acc - am * a) / (1 - am)
        q_star = q + h * v + c1 * a + c2 * a_star
        v_star = v + h * ((1 - gamma) * a + gamma * a_star)
        qv[:model.size], qv[model.size:] = q_star, v_star
        c = KD @ qv - model.f
        x = acc
        f = np.zeros(model.size)
        model.nonlinear(State(q_star, v_star, x, bq, gv), contacts, f)
        for it in range(12):
            xt = lu.solve(f - c)  # the update with S alone
            iterations += 1
            # Newton: the tangent of the contacts and slack droppers as a low-rank update of S
            # (Woodbury), so S stays factorised: J = S + W diag(kappa) W^T, U = S^-1 W
            terms, U = tangent_terms()
            kd = np.array([kap for _, _, kap in terms])
            if kd.any():
                A = np.array([[val @ U[idx, j] for j in range(len(terms))] for idx, val, _ in terms])
                dx = x - xt
                g = np.linalg.solve(np.eye(len(terms)) + kd[:, None] * A,
                                    kd * np.array([val @ dx[idx] for idx, val, _ in terms]))
                x = xt + U @ g
            else:
                g, x = np.zeros(len(terms)), xt
            f_new = np.zeros(model.size)
            model.nonlinear(State(q_star, v_star, x, bq, gv), contacts, f_new)
            # residual S x + c - f(x) without a product with S: S x = f - c + W g
            r = f - f_new
            for (idx, val, _), gi in zip(terms, g):
                r[idx] += gi * val
            f = f_new
            if np.max(np.abs(r)) <= tol:
                break
        else:
            raise divergence_error(cfg, t, "Newton did not converge in 12 iterations")
        if not np.isfinite(x.sum()):
            raise divergence_error(cfg, t, "the solution is no longer finite")
        a = ca * x + a_star
        acc, q, v = x, q_star + bq * x, v_star + gv * x
        times.append(t)
        uplift.append(q[model.uplift_dofs])
        record(State(q, v, x))
        if progress is not None and step % every == 0:
            progress(t, lead.start + cfg.speed * t)
    t_dyn = _time.perf_counter() - t0

    tt = np.array(times)
    up = np.array(uplift) + model.reference[model.uplift_dofs][None, :] - model.static_support_dy[None, :]
    positions = {p.name: p.start + cfg.speed * tt for p in cfg.pantographs}
    strips = [StripSeries(name, s.name, s.x_offset, np.array(fs), np.array(hs)) for name, s, fs, hs in series]
    return RunResult(cfg, tt, positions, strips, np.array(cfg.catenary.support_x), up,
                     {"static": start.wall_time, "build": t_build, "dynamics": t_dyn}, steps, iterations, {},
                     None, {"coordinates": model.size, "bandwidth": lu.bandwidth})

