"""The fast solver's integrator: Arnold and Bruls' generalized-alpha (``pantocat.laws``, with
Exudyn's parameters) or Newmark, forces at t_n+1, on the Newton matrix S = M + gamma' D + beta' K
factorised once by LAPACK's banded Cholesky; and the start state with its consistent accelerations.
The steps themselves run compiled (``step.run_steps``)."""
from __future__ import annotations

import numpy as np
from scipy import sparse
from scipy.linalg.lapack import dpbtrf, dpbtrs
from scipy.sparse.linalg import splu

from ... import laws
from ...config.simulation import SimulationConfig
from ...pantograph import mean_contact_force
from .banded import KD_FIXED, banded_cholesky
from .elements import nonlinear, place
from .model import LinearModel
from .records import Kernel


class BandedCholesky:
    """Solve S x = b for a banded symmetric positive definite S with LAPACK's banded Cholesky;
    a back-substitution costs ~bandwidth x size flops."""

    def __init__(self, S: sparse.spmatrix):
        P = sparse.coo_matrix(S)
        self.bandwidth = int(np.max(np.abs(P.row - P.col)))
        ab = np.zeros((self.bandwidth + 1, S.shape[0]))
        upper = P.col >= P.row
        np.add.at(ab, (self.bandwidth + P.row[upper] - P.col[upper], P.col[upper]), P.data[upper])
        if self.bandwidth <= 2 * KD_FIXED:  # the planar lines, and a 3D line in two lanes (16)
            self.factor, info = dpbtrf(ab, lower=0)
        else:  # wider bands: LAPACK's dpbtrf took 0.29 s on the EN line's S at kd = 18 against 2 ms
            # at kd = 16 (same process), this loop 0.01 s (but its first call loads numba: 0.25 s)
            info = banded_cholesky(ab)
            self.factor = ab
        if info != 0:
            raise ValueError(f"the Newton matrix is not positive definite (LAPACK info {info})")

    def solve(self, b: np.ndarray) -> np.ndarray:
        """Overwrites ``b``."""
        return dpbtrs(self.factor, b, lower=0, overwrite_b=1)[0]


class LaneFactors:
    """S of a model numbered in two lanes (``model3d``) split as S = B + E: each lane's factor (B),
    the entries between the lanes (E), and the block Jacobi sweeps ``banded.lane_solve`` takes for
    its error below ``TARGET`` in its worst direction: the error of x_k falls as rho(B^-1 E)^(k+1),
    rho estimated here by power iteration (with a margin of 10); -1 where more than ``MOST`` sweeps
    would be needed (the whole factor solves then). On the EN line rho = 2.2e-6: one sweep (bound
    4.9e-10); the whole EN run then moved by 6e-13 of its largest force from the whole factor's,
    as with two sweeps, and by 4e-9 in the lateral series with none (docs/performance.md)."""

    MOST = 3
    TARGET = 1e-9

    def __init__(self, S: sparse.spmatrix):
        S = sparse.csr_matrix(S)
        self.factors = [BandedCholesky(S[lane::2, lane::2]) for lane in (0, 1)]
        P = S.tocoo()
        odd = (P.col - P.row) % 2 == 1
        self.cross = sparse.csr_matrix((P.data[odd], (P.row[odd], P.col[odd])), shape=S.shape)
        self.rho = self._spectral_radius() if self.cross.nnz else 0.0
        self.sweeps = self._sweeps(10.0 * self.rho)

    def _sweeps(self, rho: float) -> int:
        """The fewest k >= 0 with rho^(k+1) <= TARGET; -1 above MOST."""
        if rho == 0.0:
            return 0
        if rho >= 1.0:
            return -1
        k = max(int(np.ceil(np.log(self.TARGET) / np.log(rho))) - 1, 0)
        return k if k <= self.MOST else -1

    def solve_apart(self, b: np.ndarray) -> np.ndarray:
        """B^-1 b."""
        x = np.empty_like(b)
        for lane, lu in enumerate(self.factors):
            x[lane::2] = lu.solve(np.ascontiguousarray(b[lane::2]))
        return x

    def _spectral_radius(self, iterations: int = 6) -> float:
        """|largest eigenvalue| of B^-1 E (they come in pairs +-lambda: two products a step)."""
        v = np.random.default_rng(0).standard_normal(self.cross.shape[0])
        rho = 0.0
        for _ in range(iterations):
            w = self.solve_apart(self.cross @ self.solve_apart(self.cross @ v))
            size = np.abs(w).max()
            if size == 0.0:
                return 0.0
            rho = float(np.sqrt(size / np.abs(v).max()))
            # values far from the droppers fall below 1e-300: subnormals made each pass 50x slower
            v = np.where(np.abs(w) > 1e-200 * size, w / size, 0.0)
        return rho


def parameters(cfg: SimulationConfig) -> tuple[float, float, float, float]:
    """(alpha_m, alpha_f, beta, gamma) as Exudyn sets them."""
    s = cfg.solver
    if s.integrator == "newmark":
        return 0.0, 0.0, 0.25, 0.5
    return laws.generalized_alpha(s.spectral_radius)


class Integrator:
    """The integrator's coefficients, S's factor, and S^-1 e_j where a strip's own column is asked."""

    def __init__(self, cfg: SimulationConfig, model: LinearModel):
        self.cfg, self.model = cfg, model
        h = self.h = cfg.solver.time_step
        self.am, self.af, self.beta, self.gamma = parameters(cfg)
        self.coefficients = laws.alpha_coefficients(h, self.am, self.af, self.beta, self.gamma)
        self.ca, self.bq, self.gv = self.coefficients[-3:]
        S = model.M + self.gv * model.D + self.bq * model.K
        self.lu = BandedCholesky(S)
        self.lanes = LaneFactors(S) if getattr(model, "lanes", False) else None
        scale = max(max(mean_contact_force(p.model, cfg.speed) for p in cfg.pantographs), 1.0)
        self.tol = cfg.solver.relative_tolerance() * scale
        self.iterations = 0

    def column(self, j: int) -> np.ndarray:
        """S^-1 e_j."""
        e = np.zeros((self.model.size, 1), order="F")
        e[j, 0] = 1.0
        return self.lu.solve(e)[:, 0]


def start(k: Kernel, model: LinearModel) -> None:
    """The start state q0 at rest and its consistent accelerations M^-1 (f + f_nl - K q0), into the
    kernel's state; the strips placed at t = 0 (their forces in ``k.contacts.force``)."""
    s = k.state
    s.q[:], s.v[:] = model.q0, 0.0
    place(0.0, k.strips, k.wire, k.contacts, k.band.rows, k.band.inv2)
    fnl = np.zeros(model.size)
    nonlinear(k.params, s.q, s.v, np.zeros(model.size), k.strips, k.contacts, k.droppers, k.dropper_state, k.stops, fnl)
    rhs = model.f + fnl - model.K @ s.q - model.D @ s.v
    if getattr(model, "lanes", False):  # M banded (16) in a 3D line's numbering: LAPACK 2 ms, splu 50
        s.acc[:] = BandedCholesky(model.M).solve(rhs)
    else:
        s.acc[:] = splu(model.M.tocsc()).solve(rhs)
    s.a[:] = s.acc
