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
        if self.bandwidth <= KD_FIXED:
            self.factor, info = dpbtrf(ab, lower=0)
        else:  # wider bands (3D): LAPACK's dpbtrf took 2.2 s on the EN line's S, this loop 0.06 s (shared machine)
            info = banded_cholesky(ab)
            self.factor = ab
        if info != 0:
            raise ValueError(f"the Newton matrix is not positive definite (LAPACK info {info})")

    def solve(self, b: np.ndarray) -> np.ndarray:
        """Overwrites ``b``."""
        return dpbtrs(self.factor, b, lower=0, overwrite_b=1)[0]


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
        self.lu = BandedCholesky(model.M + self.gv * model.D + self.bq * model.K)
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
    s.acc[:] = splu(model.M.tocsc()).solve(model.f + fnl - model.K @ s.q - model.D @ s.v)
    s.a[:] = s.acc
