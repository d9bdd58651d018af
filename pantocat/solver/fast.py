"""The fast solver (``solver: {mode: fast}``): the tensioned-beam catenary and lumped pantographs,
integrated by pantocat's own sparse generalized-alpha on scipy, for parametric studies.

Same equations as Exudyn's monolithic solver with ``wire_model: tensioned_beam`` (the wire
matrices are the very same, catenary/linearised.py; the static state is Exudyn's ANCF statics),
but with the vertical coordinates only and without a general solver's per-coordinate work: the
system is linear except for a few dozen one-sided springs (slack droppers, bump stops) and the
moving contacts. So the Newton matrix S = M + gamma' D + beta' K (x = the accelerations at
t_{n+1}) is factorised once; the tangent of the contacts and slack droppers enters Newton as a
low-rank update of S (Woodbury), so a step costs about one sparse back-substitution plus the
non-linear forces of those few coordinates. The time integrator is Arnold and Bruls'
generalized-alpha with Exudyn's parameters (or Newmark), forces at t_{n+1}.

The step runs compiled (``fast_kernel``, numba: many steps per call, no Python per step); the
numpy ``Integrator.step`` below is the readable reference it is tested against
(tests/solver/test_fast_kernel.py: same Newton iterations, forces within 1e-9 relative).
tests/solver/test_fast.py compares the solver with the Exudyn run of the same model.
"""
from __future__ import annotations

import pickle
import time as _time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import sparse
from scipy.linalg.lapack import dgesv, dpbtrf, dpbtrs
from scipy.sparse.csgraph import reverse_cuthill_mckee
from scipy.sparse.linalg import splu

from ..catenary.builder import nodal_extras
from ..catenary.cable2d import hermite
from ..catenary.linearised import axial_forces, element_properties, tensioned_beam_elements
from ..cache import cache_folder
from ..catenary.geometry import LineGeometry
from ..catenary.handles import WireHandles
from ..catenary.static_cache import atomic_write, cached_static_equilibrium, static_key
from ..catenary.statics import StaticSolution
from ..config.pantograph import LumpedPantograph
from ..config.simulation import SimulationConfig
from ..contact.moving_contact import contact_force, static_penetration
from ..pantograph import mean_contact_force
from ..pantograph.lumped import chain_links, static_deflections
from .result import RunResult, StripSeries
from .drawing import describe_linear
from .scaffold import RunScaffold, divergence_error


@dataclass
class OneSided:
    """Tension-only springs (droppers) between coordinates i and j, u = q_i - q_j - u0: the taut
    spring is in K and D; where u <= 0 its force is taken back out as a correction."""

    i: np.ndarray         # coordinate of the first end
    j: np.ndarray         # coordinate of the second end (-1: ground)
    k: np.ndarray
    c: np.ndarray
    u0: np.ndarray        # u = q_i - q_j - u0

    def __post_init__(self):
        self.n = len(self.i)
        self.ij = np.concatenate([self.i, self.j])
        self.damped = bool(np.any(self.c))


def spring_matrix(size: int, i, j, k) -> sparse.csr_matrix:
    """Sum of k (e_i - e_j)(e_i - e_j)^T, j = -1 meaning ground."""
    i, j, k = np.asarray(i), np.asarray(j), np.asarray(k, dtype=float)
    g = j >= 0
    r = np.concatenate([i, j[g], i[g], j[g]])
    c = np.concatenate([i, j[g], j[g], i[g]])
    v = np.concatenate([k, k[g], -k[g], -k[g]])
    return sparse.csr_matrix((v, (r, c)), shape=(size, size))


@dataclass
class _Blocks:
    """The system's matrices as they are assembled, in the natural numbering: the wires' vertical
    coordinates wire after wire (value, slope per node), then one coordinate per pantograph mass."""

    M: list
    D: list
    K: list
    q_s: list          # static state of each wire's coordinates
    reference: list    # reference coordinates of each wire


@dataclass
class FastCatenary:
    """What the fast solver takes from the ANCF statics: the wires' tensioned-beam matrices about
    the static state, the wire handles, the line geometry and the droppers' data. It holds no Exudyn
    object, so it is kept in the cache folder beside the static state (``cached_fast_catenary``): a
    run that finds it neither rebuilds the Exudyn statics nor assembles the wire matrices."""

    contact_wire: WireHandles
    messenger_wire: WireHandles | None
    geometry: LineGeometry
    dropper_stiffness: np.ndarray
    dropper_lengths: np.ndarray
    blocks: _Blocks
    offset: dict            # wire name -> its first coordinate
    n_catenary: int


def fast_catenary(cfg: SimulationConfig, static: StaticSolution) -> FastCatenary:
    """Tensioned-beam M, D, K of every wire about the static state, with the lumped masses."""
    h = static.handles
    cable = h.contact_wire.cable
    V = len(cable.vertical)
    wires = [w for w in (h.contact_wire, h.messenger_wire) if w is not None]
    cw_extras, mw_extras = nodal_extras(cfg.catenary, static.geometry, static.form, h.contact_wire,
                                        h.messenger_wire)
    extras = {"contact_wire": cw_extras, "messenger_wire": mw_extras}
    state = static.node_state()
    vertical, position = list(cable.vertical), [cable.X, cable.Y]
    offset, out, n = {}, _Blocks([], [], [], [], []), 0
    for w in wires:
        nodes = len(w.nodes)
        r0 = np.array([static.mbs.GetNodeParameter(nd, 'referenceCoordinates') for nd in w.nodes])
        q_node = np.array([state[nd] for nd in w.nodes])
        xy = r0[:, position] + q_node[:, position]
        p = element_properties(static.mbs, w.elements)
        k_e, m_e, d_e = tensioned_beam_elements(xy, p, axial_forces(static.mbs, w.elements, p["length"]))
        dofs = V * np.arange(nodes - 1)[:, None] + np.arange(2 * V)[None, :]
        rows, cols = np.repeat(dofs, 2 * V, axis=1).ravel(), np.tile(dofs, (1, 2 * V)).ravel()
        shape = (V * nodes, V * nodes)
        out.K.append(sparse.csr_matrix((k_e.ravel(), (rows, cols)), shape=shape))
        out.D.append(sparse.csr_matrix((d_e.ravel(), (rows, cols)), shape=shape))
        on_height = np.zeros(V)
        on_height[vertical.index(cable.Y)] = 1.0
        lumped = np.repeat(extras[w.name].mass, V) * np.tile(on_height, nodes)  # on heights, not slopes
        out.M.append(sparse.csr_matrix((m_e.ravel(), (rows, cols)), shape=shape) + sparse.diags(lumped))
        offset[w.name] = n
        out.q_s.append(q_node[:, vertical].ravel())
        out.reference.append(r0[:, vertical].ravel())
        n += V * nodes
    return FastCatenary(h.contact_wire, h.messenger_wire, static.geometry,
                        np.asarray(static.form.dropper_stiffness, dtype=float),
                        np.asarray(static.form.dropper_lengths, dtype=float), out, offset, n)


FAST_LAYOUT = 1  # bump when FastCatenary or fast_catenary changes
_LIVE_FAST: dict[str, FastCatenary] = {}  # this process's last ones: a warm sweep worker reuses them


def cached_fast_catenary(cfg: SimulationConfig) -> FastCatenary:
    """``fast_catenary`` of the static state ``cached_static_equilibrium`` gives, kept beside it in
    the cache folder (same key, so a changed model or mesh rebuilds it; a file that does not load
    is rebuilt and rewritten)."""
    folder = cache_folder()
    if folder is None:
        return fast_catenary(cfg, cached_static_equilibrium(cfg.catenary, cfg.solver.element_length, n_probes=1))
    key = static_key(cfg.catenary, cfg.solver.element_length)[0]
    if key in _LIVE_FAST:
        return _LIVE_FAST[key]
    path = folder / f"{key}.fast-v{FAST_LAYOUT}.pkl"
    try:
        cat = pickle.loads(path.read_bytes())
        if not isinstance(cat, FastCatenary):
            raise TypeError(type(cat).__name__)
    except Exception:  # missing, truncated, from another layout: build it again
        cat = fast_catenary(cfg, cached_static_equilibrium(cfg.catenary, cfg.solver.element_length, n_probes=1))
        try:
            atomic_write(path, lambda tmp: Path(tmp).write_bytes(pickle.dumps(cat, protocol=pickle.HIGHEST_PROTOCOL)))
        except OSError:
            pass
    if len(_LIVE_FAST) >= 2:
        _LIVE_FAST.pop(next(iter(_LIVE_FAST)))
    _LIVE_FAST[key] = cat
    return cat


class LinearModel:
    """Matrices and non-linear elements of one simulation, vertical coordinates only.

    Linearised about the unloaded static state q_s of the ANCF catenary, where gravity, tensions,
    droppers and supports balance: the catenary's equations are M q'' + D q' + K (q - q_s) = f_nl,
    with no constant load left to carry. The pantographs' static force is then applied to this
    linear catenary (one sparse solve), so the start state is an exact equilibrium of the model.

    Layout: of each cable node the fast solver keeps the vertical field (``cable.vertical``: height
    and slope), so a wire of n nodes has ``V * n`` coordinates, V = 2.

    ``chains=False``: the catenary alone, the pantographs elsewhere (``solver/fast_cosim.py``);
    ``pantographs`` then gives each one's strip height at the start, and no coordinates."""

    def __init__(self, cfg: SimulationConfig, static: StaticSolution | FastCatenary, chains: bool = True):
        cat = static if isinstance(static, FastCatenary) else fast_catenary(cfg, static)
        self.cfg, self.catenary, self.chains = cfg, cat, chains
        self.cable = cat.contact_wire.cable
        self.V = len(self.cable.vertical)
        self.cw = cat.contact_wire
        self.node_x = [float(v) for v in cat.contact_wire.node_x]  # floats: read every step
        blocks = cat.blocks
        self.offset, self.n_catenary = cat.offset, cat.n_catenary
        q_s = np.concatenate(blocks.q_s)
        self.reference = np.concatenate(blocks.reference)
        m_p, links, stops, fp, qp = self._pantograph_chains()
        n, N = self.n_catenary, self.size
        M = self._pad(blocks.M) + sparse.diags(np.concatenate([np.zeros(n), m_p]))
        K, D = self._pad(blocks.K), self._pad(blocks.D)
        K = K + spring_matrix(N, *links[:2], links[2])
        D = D + spring_matrix(N, *links[:2], links[3])
        K, D = self._supports(K, D)
        K, D = self._droppers(K, D)
        self.stops = None
        if stops:
            st = np.array(stops, dtype=float)
            self.stops = (st[:, 0].astype(int), st[:, 1].astype(int), st[:, 2], st[:, 3], st[:, 4])
        # the catenary balances itself at q_s; the pantographs carry their uplift
        q_static = np.concatenate([q_s, np.zeros(N - n)])
        self.f = K @ q_static
        self.f[n:] = fp
        self._start_state(K, q_static, qp)
        self.support_y_static = (self.reference + q_s)[self.uplift_dofs]
        self._renumber(M, K, D)

    # -- assembly, in named steps ------------------------------------------------------------
    def height_dofs(self, wire: str, nodes: np.ndarray | int):
        """Coordinates of the heights at these node indices of a wire."""
        return self.offset[wire] + self.V * nodes + list(self.cable.vertical).index(self.cable.Y)

    def _pantograph_chains(self):
        """One coordinate per mass, head first: masses, links (i, j, k, c), bump stops, loads and
        the chain's static deflection under its mean force."""
        cfg = self.cfg
        n = self.n_catenary
        self.pantographs = []
        m_p, rows, cols, kv, dv, fp, qp = [], [], [], [], [], [], []
        stops: list[tuple] = []
        for pl in cfg.pantographs if self.chains else ():
            model: LumpedPantograph = pl.model
            dy = static_deflections(model, mean_contact_force(model, cfg.speed), cfg.speed)
            first = n + len(m_p)
            idx = list(range(first, first + len(model.masses)))
            for link in chain_links(model):
                i, below = idx[link.upper], idx[link.lower] if link.lower >= 0 else -1
                rows.append(i), cols.append(below), kv.append(link.stiffness), dv.append(link.damping)
                if link.stop_up is not None:
                    stops += [(i, below, link.stop_stiffness, link.stop_up, 1.0),
                              (i, below, link.stop_stiffness, -link.stop_down, -1.0)]
            m_p += [m.mass for m in model.masses]
            load = np.zeros(len(idx))
            load[-1] += model.static_uplift
            load[0] += model.aerodynamic_force(cfg.speed)
            fp += list(load)
            qp += list(dy)
            self.pantographs.append((pl, idx, dy[0]))
        if not self.chains:
            self.pantographs = [(pl, [], 0.0) for pl in cfg.pantographs]
        self.size = n + len(m_p)
        return m_p, (rows, cols, kv, dv), stops, fp, qp

    def _pad(self, blocks) -> sparse.csr_matrix:
        N, n = self.size, self.n_catenary
        return sparse.block_diag(blocks + [sparse.csr_matrix((N - n, N - n))], format="csr")

    def _supports(self, K, D):
        """Supports: vertical springs to ground (their preload is part of the static balance)."""
        cat, geo, fc = self.cfg.catenary, self.catenary.geometry, self.catenary
        sup_i, sup_k, sup_c = [], [], []
        for w, support in ((fc.contact_wire, cat.steady_arms), (fc.messenger_wire, cat.messenger_supports)):
            if w is not None:
                dofs = self.height_dofs(w.name, geo.support_nodes)
                sup_i.append(dofs)
                sup_k.append(np.full(len(dofs), support.stiffness))
                sup_c.append(np.full(len(dofs), support.damping))
        sup_i = np.concatenate(sup_i)
        K = K + spring_matrix(self.size, sup_i, -np.ones_like(sup_i), np.concatenate(sup_k))
        D = D + spring_matrix(self.size, sup_i, -np.ones_like(sup_i), np.concatenate(sup_c))
        self.uplift_dofs = self.height_dofs("contact_wire", geo.support_nodes)
        return K, D

    def _droppers(self, K, D):
        """Droppers: taut springs in K and D, u = length - free length; slack is a correction."""
        fc, geo = self.catenary, self.catenary.geometry
        self.droppers = None
        if fc.messenger_wire is None:
            return K, D
        top = self.height_dofs("messenger_wire", geo.dropper_nodes)
        bot = self.height_dofs("contact_wire", geo.dropper_nodes)
        k = fc.dropper_stiffness
        u0 = fc.dropper_lengths - (self.reference[top] - self.reference[bot])
        self.droppers = OneSided(top, bot, k, np.full_like(k, self.cfg.catenary.droppers.damping), u0)
        return K + spring_matrix(self.size, top, bot, k), D + spring_matrix(self.size, top, bot, self.droppers.c)

    def _start_state(self, K, q_static: np.ndarray, qp: list) -> None:
        """The catenary under each pantograph's mean force (linear static solve), the strips pressing
        into the wire by the static penetration of that force."""
        cfg, n = self.cfg, self.n_catenary
        strips = []  # (force per strip, [(coordinates, shape functions) under each strip])
        for pl, idx, dy0 in self.pantographs:
            under = []
            for st in pl.model.strips:
                i, xi, length = self.cw.segment_at(pl.start + st.x_offset)
                under.append((self._element_slice(i), np.array(hermite(xi, length)[0])))
            strips.append((mean_contact_force(pl.model, cfg.speed) / len(pl.model.strips), under))
        preload = np.zeros(n)
        for f_strip, under in strips:
            for sl, shape in under:
                preload[sl] += f_strip * shape
        self.q0 = q_static.copy()
        self.q0[:n] += splu(K[:n][:, :n].tocsc()).solve(preload)
        self.q0[n:] = qp
        heads = []
        for (pl, idx, dy0), (f_strip, under) in zip(self.pantographs, strips):
            y_wire = np.mean([shape @ (self.reference[sl] + self.q0[sl]) for sl, shape in under])
            head = float(y_wire) + static_penetration(cfg.contact, f_strip)
            heads.append((pl, idx, head - dy0))  # strip height = reference + head coordinate
        self.pantographs = heads

    def _element_slice(self, element: int) -> slice:
        """The contact wire element's (y0, y0', y1, y1') in the natural numbering."""
        base = self.offset["contact_wire"] + self.V * element
        return slice(base, base + 2 * self.V)

    def _renumber(self, M, K, D) -> None:
        """Number the coordinates in reverse Cuthill-McKee order (the droppers tie the two wires
        together node by node): S is then banded, and its Cholesky factor too."""
        N, n = self.size, self.n_catenary
        perm = reverse_cuthill_mckee((M + K + D).tocsr(), symmetric_mode=True)
        self.new = np.empty_like(perm)
        self.new[perm] = np.arange(len(perm))  # new index of each coordinate
        self.M, self.K, self.D = (X.tocsr()[perm][:, perm].tocsr() for X in (M, K, D))
        self.reference = np.concatenate([self.reference, np.zeros(N - n)])[perm]  # pantographs: displacements
        self.f, self.q0 = self.f[perm], self.q0[perm]
        self.uplift_dofs = self.new[self.uplift_dofs]
        self.pantographs = [(p, [int(self.new[i]) for i in idx], ref) for p, idx, ref in self.pantographs]
        if self.droppers is not None:
            d = self.droppers
            self.droppers = OneSided(self.new[d.i], self.new[d.j], d.k, d.c, d.u0)
        if self.stops is not None:
            i, j, k, limit, side = self.stops
            self.stops = (self.new[i], np.where(j >= 0, self.new[np.maximum(j, 0)], -1), k, limit, side)

    def cw_dofs(self, element: int) -> np.ndarray:
        """Coordinates (y0, y0', y1, y1') of a contact-wire element, in the solver's numbering."""
        return self.new[self._element_slice(element)]

    # -- non-linear forces --------------------------------------------------------------------
    def nonlinear(self, st: "State", contacts: list["Contact"], out: np.ndarray) -> None:
        """Add the one-sided corrections and the contact forces in state ``st`` to ``out``."""
        d = self.droppers
        self.slack = ()
        if d is not None:
            u = st.q(d.ij)
            u = u[:d.n] - u[d.n:] - d.u0
            j = np.flatnonzero(u <= 0.0)
            if j.size:
                self.slack = j
                # the taut spring in K, D pushes a slack dropper: take that force back out
                fs = d.k[j] * u[j]
                if d.damped:
                    fs += d.c[j] * (st.v(d.i[j]) - st.v(d.j[j]))
                out[d.i[j]] += fs  # a dropper's two ends are distinct coordinates
                out[d.j[j]] -= fs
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
        s0, s1, s2, s3 = hermite(xi, self.length)[0]
        self.shape = np.array((s0, s1, s2, s3))
        self.ref_w = float(self.shape @ self.ref_dofs)
        self.w_value = np.array((1.0, -s0, -s1, -s2, -s3))

    def evaluate(self, st: State, out: np.ndarray) -> None:
        """Add -F w to ``out``; keep F and its tangent dF/dx for Newton."""
        w, idx = self.w_value, self.w_index
        wx = float(w @ st.x[idx])  # q = q* + bq x, v = v* + gv x, all along w
        gap = self.ref_s - self.ref_w + float(w @ st.qs[idx]) + st.bq * wx
        f = contact_force(self.law, gap, float(w @ st.vs[idx]) + st.gv * wx)
        self.kappa = 0.0
        if f > 0.0:
            law = self.law
            k = law.stiffness * (1.0 if law.exponent == 1.0 else law.exponent * gap ** (law.exponent - 1.0))
            self.kappa = k * st.bq + law.damping * st.gv
        self.force = f
        out[idx] -= f * w


class BandedCholesky:
    """Solve S x = b for a banded symmetric positive definite S with LAPACK's banded Cholesky;
    a back-substitution costs ~bandwidth x size flops."""

    def __init__(self, S: sparse.spmatrix):
        P = sparse.coo_matrix(S)
        self.bandwidth = int(np.max(np.abs(P.row - P.col)))
        ab = np.zeros((self.bandwidth + 1, S.shape[0]))
        upper = P.col >= P.row
        np.add.at(ab, (self.bandwidth + P.row[upper] - P.col[upper], P.col[upper]), P.data[upper])
        self.factor, info = dpbtrf(ab, lower=0)
        if info != 0:
            raise ValueError(f"the Newton matrix is not positive definite (LAPACK info {info})")

    def solve(self, b: np.ndarray) -> np.ndarray:
        """Overwrites ``b``."""
        return dpbtrs(self.factor, b, lower=0, overwrite_b=1)[0]


def _parameters(cfg: SimulationConfig) -> tuple[float, float, float, float]:
    """(alpha_m, alpha_f, beta, gamma) as Exudyn sets them."""
    s = cfg.solver
    if s.integrator == "newmark":
        return 0.0, 0.0, 0.25, 0.5
    r = s.spectral_radius
    am, af = (2 * r - 1) / (r + 1), r / (r + 1)
    gamma = 0.5 + af - am
    return am, af, 0.25 * (gamma + 0.5) ** 2, gamma


class Integrator:
    """Arnold-Bruls generalized-alpha on the model, one step at a time: predict from t_n, then Newton
    on the accelerations x at t_n+1 with S factorised once and the tangent of the contacts and slack
    droppers as a low-rank (Woodbury) correction from cached columns of S^-1."""

    def __init__(self, cfg: SimulationConfig, model: LinearModel, contacts: list[Contact]):
        self.cfg, self.model, self.contacts = cfg, model, contacts
        h = self.h = cfg.solver.time_step
        am, af, beta, gamma = self.am, self.af, self.beta, self.gamma = _parameters(cfg)
        self.ca = (1 - af) / (1 - am)
        self.bq, self.gv = h * h * beta * self.ca, h * gamma * self.ca
        self.c1, self.c2 = h * h * (0.5 - beta), h * h * beta
        self.lu = BandedCholesky(model.M + self.gv * model.D + self.bq * model.K)
        scale = max(max(mean_contact_force(p.model, cfg.speed) for p in cfg.pantographs), 1.0)
        self.tol = cfg.solver.newton_tolerance * scale
        self.columns: dict[int, np.ndarray] = {}
        self.slack_u: dict[int, tuple] = {}
        N = model.size
        self.KD = sparse.hstack([model.K, model.D]).tocsr()  # one product per step for K q* + D v*
        self.qv = np.empty(2 * N)
        self.q_star, self.v_star = self.qv[:N], self.qv[N:]  # views: K q* + D v* = KD @ qv
        self.a_star, self.r = np.empty(N), np.empty(N)
        self.iterations = 0

    def start(self) -> None:
        """The start state and its consistent accelerations."""
        model = self.model
        self.q, self.v = model.q0.copy(), np.zeros(model.size)
        for ct in self.contacts:
            ct.place(0.0)
        fnl = np.zeros(model.size)
        model.nonlinear(State(self.q, self.v, np.zeros(model.size)), self.contacts, fnl)
        self.acc = splu(model.M.tocsc()).solve(model.f + fnl - model.K @ self.q - model.D @ self.v)
        self.a = self.acc.copy()

    # -- S^-1 columns ---------------------------------------------------------------------------
    def column(self, j: int) -> np.ndarray:
        """S^-1 e_j, kept while a contact or a slack dropper is on coordinate j."""
        if j not in self.columns:
            self.columns_for([j])
        return self.columns[j]

    def columns_for(self, js) -> None:
        """S^-1 e_j for all j in ``js`` not known yet, in one multi-right-hand-side solve."""
        columns = self.columns
        missing = [int(j) for j in js if int(j) not in columns]
        if not missing:
            return
        if len(columns) > 16 * len(self.contacts) + 64:
            keep = {d for ct in self.contacts for d in ct.w_index}
            for old in [k for k in columns if k not in keep]:
                del columns[old]
        e = np.zeros((self.model.size, len(missing)), order="F")
        e[missing, np.arange(len(missing))] = 1.0
        z = self.lu.solve(e)
        for k, j in enumerate(missing):
            columns[j] = z[:, k]

    def tangent_terms(self) -> tuple[list, list]:
        """Per force term whose tangent is not in S: (coordinates, weights w, kappa), and S^-1 w."""
        drop = self.model.droppers
        terms, cols = [], []
        for ct in self.contacts:
            terms.append((ct.w_index, ct.w_value, ct.kappa))
            cols.append(ct.w_value @ ct.columns)
        for j in self.model.slack:  # S holds the taut dropper: a slack one takes its stiffness out
            if j not in self.slack_u:
                self.slack_u[j] = (np.array([drop.i[j], drop.j[j]]), np.array([1.0, -1.0]),
                                   self.column(drop.i[j]) - self.column(drop.j[j]))
            idx, val, u = self.slack_u[j]
            terms.append((idx, val, -(drop.k[j] * self.bq + drop.c[j] * self.gv)))
            cols.append(u)
        return terms, cols

    # -- one step -------------------------------------------------------------------------------
    def predict(self, t: float) -> np.ndarray:
        """Place the contacts at t and predict q*, v* (everything known at t_n); returns K q* + D v* - f."""
        h, am, af, gamma = self.h, self.am, self.af, self.gamma
        for ct in self.contacts:
            ct.place(t)
            if ct.columns is None:  # a new element under the strip
                self.columns_for(ct.w_index)
                ct.columns = np.vstack([self.columns[int(j)] for j in ct.w_index])
        # in place: these vectors are the size of the model
        np.multiply(self.acc, af / (1 - am), out=self.a_star)
        if am:
            self.a_star -= (am / (1 - am)) * self.a
        np.multiply(self.a, self.c1, out=self.q_star)
        self.q_star += self.q
        self.q_star += h * self.v
        self.q_star += self.c2 * self.a_star
        np.multiply(self.a, h * (1 - gamma), out=self.v_star)
        self.v_star += self.v
        self.v_star += (h * gamma) * self.a_star
        c = self.KD @ self.qv
        c -= self.model.f
        return c

    def low_rank_correction(self, x: np.ndarray, xt: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Newton's update with J = S + W diag(kappa) W^T, U = S^-1 W, from the update ``xt`` with S
        alone: (x, g, W, index)."""
        terms, U = self.tangent_terms()
        kd = np.array([kap for _, _, kap in terms])
        m = len(terms)
        index = np.concatenate([idx for idx, _, _ in terms])
        W = np.zeros((m, len(index)))  # the terms' weights, each on its own coordinates
        at = 0
        for i, (idx, val, _) in enumerate(terms):
            W[i, at:at + len(idx)] = val
            at += len(idx)
        if not kd.any():
            return xt, np.zeros(m), W, index
        A = W @ np.array([u[index] for u in U]).T  # W^T S^-1 W
        wd = W @ (x[index] - xt[index])
        g = kd * wd / (1.0 + kd * A[0, 0]) if m == 1 else dgesv(np.eye(m) + kd[:, None] * A, kd * wd)[2]
        x = xt.copy()
        for gi, u in zip(g, U):
            x += gi * u
        return x, g, W, index

    def newton(self, t: float, c: np.ndarray) -> np.ndarray:
        """The accelerations at t_n+1 (raises the divergence report if Newton fails)."""
        N, bq, gv = self.model.size, self.bq, self.gv
        x = self.acc
        f = np.zeros(N)
        self.model.nonlinear(State(self.q_star, self.v_star, x, bq, gv), self.contacts, f)
        for _ in range(12):
            xt = self.lu.solve(f - c)  # the update with S alone
            self.iterations += 1
            x, g, W, index = self.low_rank_correction(x, xt)
            f_new = np.zeros(N)
            self.model.nonlinear(State(self.q_star, self.v_star, x, bq, gv), self.contacts, f_new)
            # residual S x + c - f(x) without a product with S: S x = f - c + W g
            np.subtract(f, f_new, out=self.r)
            np.add.at(self.r, index, g @ W)
            f = f_new
            if np.max(np.abs(self.r)) <= self.tol:
                return x
        raise divergence_error(self.cfg, t, "Newton did not converge in 12 iterations")

    def step(self, t: float) -> None:
        x = self.newton(t, self.predict(t))
        if not np.isfinite(x.sum()):
            raise divergence_error(self.cfg, t, "the solution is no longer finite")
        self.a = self.a_star + self.ca * x
        self.acc = x
        self.q = self.q_star + self.bq * x
        self.v = self.v_star + self.gv * x


def _step_numpy(integrator: Integrator, model: LinearModel, contacts: list[Contact], steps: int,
                scaffold: RunScaffold, frames: "_Frames | None" = None):
    """The reference stepping in numpy (what the compiled kernel is tested against): per step the
    contact forces, strip heights and support heights."""
    forces, heights, uplift = (np.empty((steps, n)) for n in (len(contacts), len(contacts), len(model.uplift_dofs)))
    h = integrator.h
    for step in range(1, steps + 1):
        t = step * h
        integrator.step(t)
        forces[step - 1] = [ct.force for ct in contacts]
        heights[step - 1] = [ct.ref_s + integrator.q[ct.dof] for ct in contacts]
        uplift[step - 1] = integrator.q[model.uplift_dofs]
        if frames is not None and step % frames.every == 0:
            frames.add(t, integrator.q)
        scaffold.report(step, t)
    return forces, heights, uplift


class _Frames:
    """The drawn coordinates every output write period, for pictures (the fast solver writes no
    Exudyn solution file)."""

    def __init__(self, cfg: SimulationConfig, drawn: np.ndarray, q0: np.ndarray):
        self.every = max(1, int(round(cfg.output.write_period / cfg.solver.time_step)))
        self.drawn = drawn
        self.t, self.q = [0.0], [q0[drawn]]

    def add(self, t: float, q: np.ndarray) -> None:
        self.t.append(t)
        self.q.append(q[self.drawn])

    def record(self) -> dict:
        return {"time": np.array(self.t), "coordinates": np.array(self.q)}


def load_kernel(integrator: Integrator, model: LinearModel, contacts: list[Contact]) -> "KernelData":
    """The kernel's arrays, and its machine code loaded (numba's on-disk cache; compiled on the first
    run after an install): a call of no steps, so that the dynamics' time is the steps' alone."""
    from . import fast_kernel as fk

    k = KernelData(integrator, model, contacts)
    rec = (np.empty((0, len(contacts))), np.empty((0, len(contacts))), np.empty((0, len(model.uplift_dofs))))
    fk.run_steps(1, 0, k.p, k.vec, k.band, k.f0, k.ct, k.cw, k.cs, k.dr, k.ds, k.st, k.up_dofs, k.work, rec)
    return k


def _step_compiled(integrator: Integrator, model: LinearModel, contacts: list[Contact], steps: int,
                   scaffold: RunScaffold, frames: _Frames | None = None, k: "KernelData | None" = None):
    """The same steps in the compiled kernel (``fast_kernel``), a progress period (or an output
    write period, when frames are drawn) per call."""
    from . import fast_kernel as fk

    k = k if k is not None else KernelData(integrator, model, contacts)
    forces, heights, uplift = (np.empty((steps, n)) for n in (len(contacts), len(contacts), len(model.uplift_dofs)))
    chunk = frames.every if frames is not None else max(scaffold.every, 50)
    done = 0
    while done < steps:
        n = min(chunk, steps - done)
        rec = (forces[done:done + n], heights[done:done + n], uplift[done:done + n])
        status, ok, solves = fk.run_steps(done + 1, n, k.p, k.vec, k.band, k.f0, k.ct, k.cw, k.cs, k.dr, k.ds, k.st,
                                          k.up_dofs, k.work, rec)
        integrator.iterations += solves
        if status != fk.OK:
            t = (done + ok + 1) * integrator.h
            why = "Newton did not converge in 12 iterations" if status == fk.NEWTON_FAILED else \
                "the solution is no longer finite"
            raise divergence_error(integrator.cfg, t, why)
        done += n
        if frames is not None and done % frames.every == 0:
            frames.add(done * integrator.h, k.vec[0])
        scaffold.report(done - done % scaffold.every, done * integrator.h)
    integrator.q = k.vec[0]
    return forces, heights, uplift


class KernelData:
    """The integrator's matrices and state as the arrays ``fast_kernel`` works on (layouts there)."""

    def __init__(self, integ: Integrator, model: LinearModel, contacts: list[Contact]):
        from .fast_kernel import KD_FIXED, band_rows, factor_rows, half_band

        N = model.size
        law = integ.cfg.contact
        self.p = np.array([integ.h, integ.am, integ.af, integ.gamma, integ.ca, integ.bq, integ.gv, integ.c1,
                           integ.c2, integ.tol, law.stiffness, law.exponent, law.damping])
        kd = _bandwidth(model.K + model.D)
        if kd <= KD_FIXED:  # symmetric half bands (fast_kernel.sym_products8), padded to 8
            kd = KD_FIXED
            self.band = (*factor_rows(integ.lu.factor), half_band(model.K, model.D), np.zeros((0, 0)))
        else:
            self.band = (*factor_rows(integ.lu.factor), band_rows(model.K, kd), band_rows(model.D, kd))
        self.f0 = np.ascontiguousarray(model.f, dtype=float)
        qp, vp = np.zeros(N + 2 * kd), np.zeros(N + 2 * kd)  # q*, v* padded for the band products
        self.vec = (integ.q.copy(), integ.v.copy(), integ.a.copy(), integ.acc.copy(),
                    qp[kd:kd + N], vp[kd:kd + N], np.zeros(N), qp, vp)
        self.work = tuple(np.zeros(N) for _ in range(5))
        self._contacts(integ, model, contacts)
        self._nonlinear_elements(model)
        self.up_dofs = np.asarray(model.uplift_dofs, dtype=np.int64)

    def _contacts(self, integ: Integrator, model: LinearModel, contacts: list[Contact]) -> None:
        n_c, N = len(contacts), model.size
        cw = model.cw
        n_el = len(cw.node_x) - 1
        elem = np.array([model.cw_dofs(e) for e in range(n_el)], dtype=np.int64)
        chord = np.array([cw.segment_at(0.5 * (cw.node_x[e] + cw.node_x[e + 1]))[2] for e in range(n_el)])
        self.cw = (np.asarray(cw.node_x, dtype=float), chord, elem, np.ascontiguousarray(model.reference[elem]))
        strip = np.array([ct.dof for ct in contacts], dtype=np.int64)
        external = np.array([ct.dof < 0 for ct in contacts], dtype=bool)
        strip[external] = 0  # any coordinate: its weight is 0
        self.ct = (strip, np.array([ct.x0 for ct in contacts]), float(integ.cfg.speed),
                   np.array([0.0 if ct.dof < 0 else ct.ref_s for ct in contacts]), np.where(external, 0.0, 1.0),
                   np.zeros((n_c, 2)))  # w0, and the external strips' (height, velocity)
        widx = np.zeros((n_c, 5), dtype=np.int64)
        widx[:, 0] = strip
        cols = np.zeros((n_c, 5, N))
        win = np.zeros((n_c, 5, 2), dtype=np.int64)  # per row of cols: where it is not zero
        for c, j in enumerate(strip):
            if not external[c]:
                cols[c, 0] = integ.column(int(j))
                nz = np.flatnonzero(cols[c, 0])
                win[c, 0] = (nz[0], nz[-1] + 1) if nz.size else (0, 0)
        slot = np.tile(np.arange(5, dtype=np.int64), (n_c, 1))  # row of cols holding each coordinate's column
        self.cs = (widx, cols, np.full(n_c, -1, dtype=np.int64), np.zeros((n_c, 5)), np.zeros(n_c),
                   win, np.zeros(n_c), np.zeros(n_c), slot)

    def _nonlinear_elements(self, model: LinearModel) -> None:
        d = model.droppers
        ints = lambda a: np.asarray(a, dtype=np.int64)  # noqa: E731
        if d is None:
            self.dr = (ints([]), ints([]), np.zeros(0), np.zeros(0), np.zeros(0))
        else:
            self.dr = (ints(d.i), ints(d.j), *(np.asarray(a, dtype=float) for a in (d.k, d.c, d.u0)))
        n_d = len(self.dr[0])
        self.ds = (np.zeros(n_d, dtype=np.bool_), np.zeros(n_d, dtype=np.bool_), np.zeros((n_d, model.size)),
                   np.zeros((n_d, 2), dtype=np.int64))  # slack, column known, S^-1 (e_top - e_bottom), its window
        if model.stops is None:
            self.st = (ints([]), ints([]), np.zeros(0), np.zeros(0), np.zeros(0))
        else:
            i, j, k, limit, side = model.stops
            self.st = (ints(i), ints(j), *(np.asarray(a, dtype=float) for a in (k, limit, side)))


def _bandwidth(A: sparse.spmatrix) -> int:
    P = sparse.coo_matrix(A)
    return int(np.max(np.abs(P.col - P.row))) if P.nnz else 0


@dataclass
class PreparedCase:
    """One case built and at its start state, ready to step (``run``, ``run_batch``)."""

    cfg: SimulationConfig
    scaffold: RunScaffold
    model: LinearModel
    contacts: list
    series: list
    integrator: "Integrator"
    start: tuple            # forces, strip heights, support heights at t = 0
    steps: int
    drawing: dict | None
    frames: "_Frames | None"
    wall: dict


def prepare_case(cfg: SimulationConfig, scaffold: RunScaffold, static: StaticSolution | FastCatenary | None) -> PreparedCase:
    """The model, contacts and integrator of one case at its start state (``run``, ``fast_batch``)."""
    t0 = _time.perf_counter()
    model = LinearModel(cfg, cached_fast_catenary(cfg) if static is None else static)
    t1 = _time.perf_counter()
    contacts, series = [], []
    for p, idx, strip_ref in model.pantographs:
        for s in p.model.strips:
            contacts.append(Contact(model, cfg.contact, idx[0], strip_ref, p.start + s.x_offset, cfg.speed))
            series.append((p.name, s))
    integrator = Integrator(cfg, model, contacts)
    integrator.start()
    start = ([ct.force for ct in contacts], [ct.ref_s + integrator.q[ct.dof] for ct in contacts],
             integrator.q[model.uplift_dofs])
    steps = int(round(cfg.duration / cfg.solver.time_step))
    pictures = cfg.output.solution_file and cfg.output.files != "statistics"
    drawing, drawn = describe_linear(cfg, model) if pictures else (None, None)
    frames = _Frames(cfg, drawn, integrator.q) if drawing else None
    return PreparedCase(cfg, scaffold, model, contacts, series, integrator, start, steps, drawing, frames,
                  {"static": t1 - t0, "build": _time.perf_counter() - t1})


def case_result(su: PreparedCase, forces: np.ndarray, heights: np.ndarray, uplift: np.ndarray, kernel: str) -> RunResult:
    """The RunResult of a prepared case from its per-step records."""
    cfg, model, steps = su.cfg, su.model, su.steps
    if su.drawing:
        su.drawing["frames"] = su.frames.record()
    tt = np.arange(steps + 1) * cfg.solver.time_step
    forces, heights, uplift = (np.vstack([first, rest]) for first, rest in zip(su.start, (forces, heights, uplift)))
    up = uplift + model.reference[model.uplift_dofs][None, :] - model.support_y_static[None, :]
    strips = [StripSeries(name, s.name, s.x_offset, forces[:, k], heights[:, k]) for k, (name, s) in enumerate(su.series)]
    return su.scaffold.result(tt, strips, up, su.wall, steps, su.integrator.iterations, {},
                              {"coordinates": model.size, "bandwidth": su.integrator.lu.bandwidth, "kernel": kernel},
                              drawing=su.drawing)


def run(cfg: SimulationConfig, scaffold: RunScaffold, static: StaticSolution | None = None,
        kernel: str = "compiled") -> RunResult:
    """Run one simulation with the fast solver (no Exudyn solution file: with ``output:
    solution_file`` on, the node heights are recorded every write period for pictures instead).
    ``kernel``: ``compiled`` (numba, fast_kernel) or ``numpy`` (the reference)."""
    su = prepare_case(cfg, scaffold, static)
    integrator, model, contacts = su.integrator, su.model, su.contacts
    t0 = _time.perf_counter()
    k = load_kernel(integrator, model, contacts) if kernel == "compiled" else None
    su.wall["kernel_load"] = _time.perf_counter() - t0
    t0 = _time.perf_counter()
    if kernel == "compiled":
        out = _step_compiled(integrator, model, contacts, su.steps, scaffold, su.frames, k)
    else:
        out = _step_numpy(integrator, model, contacts, su.steps, scaffold, su.frames)
    su.wall["dynamics"] = _time.perf_counter() - t0
    return case_result(su, *out, kernel)
