"""The fast solver's step in numpy, written apart from the compiled one: the oracle that
tests/solver/test_fast_kernel.py checks ``pantocat.solver.fast.step`` against (the same algorithm,
so the same Newton iterations, forces within round-off). Readable, not fast: per step the
strips' placement, the predictor, Newton with the contacts' and slack droppers' tangent as a
Woodbury correction from cached columns of S^-1, and the update, all in vector numpy."""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np
from scipy import sparse
from scipy.linalg.lapack import dgesv
from scipy.sparse.linalg import splu

from pantocat.catenary.cable2d import hermite
from pantocat.solver.fast.catenary import cached_linear_line
from pantocat.solver.fast.integrator import Integrator
from pantocat.solver.fast.model import LinearModel
from pantocat.solver.scaffold import divergence_error


class State:
    """q = q* + bq x, v = v* + gv x (x: the accelerations Newton solves for), read where needed."""

    def __init__(self, q_star, v_star, x, bq: float = 0.0, gv: float = 0.0):
        self.qs, self.vs, self.x, self.bq, self.gv = q_star, v_star, x, bq, gv

    def q(self, i):
        return self.qs[i] + self.bq * self.x[i]

    def v(self, i):
        return self.vs[i] + self.gv * self.x[i]


class Contact:
    """A strip on the contact wire: gap g = w.q + const, w = e_strip - sum_k N_k e_wire_k."""

    def __init__(self, model: LinearModel, law, strip_dof: int, strip_reference: float, x0: float, speed: float):
        self.model, self.law, self.dof, self.ref_s, self.x0, self.speed = model, law, strip_dof, strip_reference, x0, speed
        self.force = self.kappa = 0.0
        self.segment = -1
        self.columns = None

    def place(self, t: float) -> None:
        x = self.x0 + self.speed * t
        nx = self.model.node_x
        i = self.segment
        if not (0 <= i < len(nx) - 1 and nx[i] <= x < nx[i + 1]):
            i, _, self.length = self.model.cw.segment_at(x)
            self.segment = i
            self.dofs = self.model.cw_dofs(i)
            self.w_index = np.concatenate([[self.dof], self.dofs])
            self.ref_dofs = self.model.reference[self.dofs]
            self.columns = None
        xi = (x - nx[i]) / (nx[i + 1] - nx[i])
        shape = np.array(hermite(xi, self.length)[0])
        self.ref_w = float(shape @ self.ref_dofs)
        self.w_value = np.concatenate([[1.0], -shape])

    def evaluate(self, st: State, out: np.ndarray) -> None:
        """Add -F w to ``out``; keep F and its tangent for Newton (the penalty law written out)."""
        w, idx, law = self.w_value, self.w_index, self.law
        wx = float(w @ st.x[idx])
        gap = self.ref_s - self.ref_w + float(w @ st.qs[idx]) + st.bq * wx
        rate = float(w @ st.vs[idx]) + st.gv * wx
        f = max(law.stiffness * gap ** law.exponent + law.damping * rate, 0.0) if gap > 0.0 else 0.0
        self.kappa = 0.0
        if f > 0.0:
            k = law.stiffness * law.exponent * gap ** (law.exponent - 1.0)
            self.kappa = k * st.bq + law.damping * st.gv
        self.force = f
        out[idx] -= f * w


def _one_field(d) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A planar model's droppers (one field: the height) as (top, bottom, direction) vectors."""
    assert d.i.shape[1] == 1, "the numpy oracle is planar"
    return d.i[:, 0], d.j[:, 0], d.direction[:, 0]


def nonlinear(model: LinearModel, st: State, contacts: list[Contact], out: np.ndarray) -> np.ndarray:
    """Add the slack droppers' corrections, the bump stops and the contacts to ``out``; the slack
    droppers' indices."""
    d, slack = model.droppers, np.zeros(0, dtype=int)
    if d is not None:
        i, j, n = _one_field(d)
        u = n * (st.q(i) - st.q(j)) - d.u0
        slack = np.flatnonzero(u <= 0.0)
        fs = (d.k[slack] * u[slack] + d.c[slack] * n[slack] * (st.v(i[slack]) - st.v(j[slack]))) * n[slack]
        out[i[slack]] += fs  # the taut spring in K, D pushes a slack dropper: take it back out
        out[j[slack]] -= fs
    if model.stops is not None:
        i, j, k, limit, side = model.stops
        u = st.q(i) - np.where(j >= 0, st.q(np.maximum(j, 0)), 0.0)
        over = (u - limit) * side > 0
        fs = k[over] * (u[over] - limit[over])
        np.add.at(out, i[over], -fs)
        g = j[over] >= 0
        np.add.at(out, j[over][g], fs[g])
    for ct in contacts:
        ct.evaluate(st, out)
    return slack


class ReferenceStepper:
    """Generalized-alpha on the model, one step at a time, in numpy."""

    def __init__(self, cfg, model: LinearModel, contacts: list[Contact]):
        self.cfg, self.model, self.contacts = cfg, model, contacts
        self.integ = ig = Integrator(cfg, model)  # coefficients and S's factor: the production ones
        self.columns: dict[int, np.ndarray] = {}
        self.KD = sparse.hstack([model.K, model.D]).tocsr()
        self.iterations = 0
        self.q, self.v = model.q0.copy(), np.zeros(model.size)
        for ct in contacts:
            ct.place(0.0)
        fnl = np.zeros(model.size)
        nonlinear(model, State(self.q, self.v, np.zeros(model.size)), contacts, fnl)
        self.acc = splu(model.M.tocsc()).solve(model.f + fnl - model.K @ self.q - model.D @ self.v)
        self.a = self.acc.copy()
        self.h, self.bq, self.gv = ig.h, ig.bq, ig.gv

    def column(self, j: int) -> np.ndarray:
        if j not in self.columns:
            e = np.zeros((self.model.size, 1), order="F")
            e[j, 0] = 1.0
            self.columns[j] = self.integ.lu.solve(e)[:, 0]
        return self.columns[j]

    def predict(self, t: float) -> np.ndarray:
        """Place the contacts at t, predict q*, v*; returns K q* + D v* - f."""
        ig = self.integ
        for ct in self.contacts:
            ct.place(t)
            if ct.columns is None:
                ct.columns = np.vstack([self.column(int(j)) for j in ct.w_index])
        h, am, af, beta, gamma = ig.h, ig.am, ig.af, ig.beta, ig.gamma
        self.a_star = self.acc * (af / (1 - am)) - (am / (1 - am)) * self.a
        self.q_star = self.a * (h * h * (0.5 - beta)) + self.q + h * self.v + (h * h * beta) * self.a_star
        self.v_star = self.a * (h * (1 - gamma)) + self.v + (h * gamma) * self.a_star
        return self.KD @ np.concatenate([self.q_star, self.v_star]) - self.model.f

    def correction(self, x: np.ndarray, xt: np.ndarray, slack: np.ndarray):
        """Newton's update with J = S + W diag(kappa) W^T from the update ``xt`` with S alone."""
        terms = [(ct.w_index, ct.w_value, ct.kappa, ct.w_value @ ct.columns) for ct in self.contacts]
        if self.model.droppers is not None:
            d = self.model.droppers
            i, k, n = _one_field(d)
            terms += [(np.array([i[j], k[j]]), np.array([n[j], -n[j]]), -(d.k[j] * self.bq + d.c[j] * self.gv),
                       n[j] * (self.column(i[j]) - self.column(k[j]))) for j in slack]
        kd = np.array([kap for _, _, kap, _ in terms])
        if not kd.any():
            return xt, [], terms
        U = np.array([u for *_, u in terms])
        A = np.array([[val @ U[b][idx] for b in range(len(terms))] for idx, val, _, _ in terms])  # W^T S^-1 W
        wd = np.array([val @ (x[idx] - xt[idx]) for idx, val, _, _ in terms])
        g = dgesv(np.eye(len(terms)) + kd[:, None] * A, kd * wd)[2]
        return xt + g @ U, g, terms

    def step(self, t: float) -> None:
        c = self.predict(t)
        N = self.model.size
        x = self.acc
        f = np.zeros(N)
        slack = nonlinear(self.model, State(self.q_star, self.v_star, x, self.bq, self.gv), self.contacts, f)
        for _ in range(12):
            xt = self.integ.lu.solve(f - c)
            self.iterations += 1
            x, g, terms = self.correction(x, xt, slack)
            f_new = np.zeros(N)
            slack = nonlinear(self.model, State(self.q_star, self.v_star, x, self.bq, self.gv), self.contacts, f_new)
            r = f - f_new  # S x + c - f(x), with S x = f - c + W g
            for gi, (idx, val, _, _) in zip(g, terms):
                np.add.at(r, idx, gi * val)
            f = f_new
            if np.max(np.abs(r)) <= self.integ.tol:
                break
        else:
            raise divergence_error(self.cfg, t, "Newton did not converge in 12 iterations")
        ig = self.integ
        self.acc, self.a = x, self.a_star + ig.ca * x
        self.q, self.v = self.q_star + self.bq * x, self.v_star + self.gv * x


def reference_run(cfg, static=None) -> SimpleNamespace:
    """The fast solver's run of ``cfg`` stepped in numpy: what ``RunResult`` has that the
    comparison needs (steps, Newton iterations, strips' force and height, support uplift)."""
    model = LinearModel(cfg, cached_linear_line(cfg) if static is None else static)
    contacts = [Contact(model, cfg.contact, idx[0], ref, p.start + s.x_offset, cfg.speed)
                for p, idx, ref in model.pantographs for s in p.model.strips]
    r = ReferenceStepper(cfg, model, contacts)
    steps = int(round(cfg.duration / cfg.solver.time_step))
    forces, heights, uplift = [[ct.force for ct in contacts]], [[ct.ref_s + r.q[ct.dof] for ct in contacts]], [r.q[model.uplift_dofs]]
    for n in range(1, steps + 1):
        r.step(n * r.h)
        forces.append([ct.force for ct in contacts])
        heights.append([ct.ref_s + r.q[ct.dof] for ct in contacts])
        uplift.append(r.q[model.uplift_dofs])
    forces, heights = np.array(forces), np.array(heights)
    up = np.array(uplift) + model.reference[model.uplift_dofs][None, :] - model.support_y_static[None, :]
    strips = [SimpleNamespace(force=forces[:, k], height=heights[:, k]) for k in range(len(contacts))]
    return SimpleNamespace(steps=steps, newton_iterations=r.iterations, strips=strips, support_uplift=up)
