"""An equivalent 3-mass chain fitted to a pantograph's dynamic stiffness at several points at once:
the strips, the upper arm and the knee, each the driving-point stiffness of one mass of the chain
(strips: the head, upper arm: the frame, knee: the base).

A frame point does not move as far as the equivalent mass it stands for (the knee sits near the
base pivot): each point other than the strips gets a kinematic ratio r, the point's motion over
its mass's coordinate, so that K_point = K_mass / r^2 (the same power through both). The ratios
are fitted with the chain's nine parameters by Nelder-Mead (non-gradient), started from the
strips-only identification (``identify.identify_three_mass``: differential evolution and
Nelder-Mead) and closed-form ratios.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import minimize

from ..config.pantograph import LumpedPantograph, PantographModel
from ..pantograph import mean_contact_force
from ..pantograph.lumped import chain_matrices
from .frf import FRFResult
from .identify import SEARCH_BOUNDS, Identification, chain_of, identify_three_mass

# which mass of the chain each named point stands for
POINT_MASS = {"strips": 0, "upper_arm": 1, "knee": 2}


def chain_point_stiffness(model: LumpedPantograph, frequencies_hz: np.ndarray, mass: int) -> np.ndarray:
    """Driving-point dynamic stiffness (complex, N/m) of a lumped chain at one of its masses, the
    others free: Z_ii - Z_ir Z_rr^-1 Z_ri (bump stops ignored)."""
    m, c, k = chain_matrices(model)
    w = 2 * np.pi * np.asarray(frequencies_hz, float)[:, None, None]
    z = k[None] + 1j * w * c[None] - w ** 2 * m[None]
    rest = [j for j in range(z.shape[1]) if j != mass]
    if not rest:
        return z[:, mass, mass]
    zr = np.linalg.solve(z[:, rest][:, :, rest], z[:, rest, mass][..., None])[..., 0]
    return z[:, mass, mass] - np.einsum("fj,fj->f", z[:, mass, rest], zr)


@dataclass
class PointIdentification:
    model: LumpedPantograph
    parameters: dict[str, dict[str, float]]   # per mass: mass kg, stiffness N/m, damping N s/m
    ratios: dict[str, float]                  # per point: its motion over its mass's coordinate
    errors: dict[str, dict[str, float]]       # per point: max_percent, rms_percent (|K|), max_phase_deg
    residual: float                           # the fit's cost at the optimum (log-magnitude squares)
    strips_only: Identification                # the start: the strips' FRF alone


def _model_k(x: np.ndarray, points: list[str], frfs: dict[str, FRFResult], ctx) -> dict[str, np.ndarray]:
    chain = chain_of(x[:9], *ctx)
    ratios = dict(zip([p for p in points if p != "strips"], 10.0 ** x[9:]))
    return {p: chain_point_stiffness(chain, frfs[p].frequencies, POINT_MASS[p]) / ratios.get(p, 1.0) ** 2
            for p in points}


def _cost(x, points, frfs, ctx) -> float:
    k = _model_k(x, points, frfs, ctx)
    total = 0.0
    for p in points:
        le = np.log(np.abs(k[p]) / np.abs(frfs[p].dynamic_stiffness))
        # the strips carry the acceptance (a max error): their worst point pushed as well
        total += float(np.mean(le ** 2)) + (0.5 * float(np.max(np.abs(le))) ** 2 if p == "strips" else 0.0)
    return total


def identify_from_points(frfs: dict[str, FRFResult], source: PantographModel, *, speed: float = 0.0,
                         seed: int = 1, max_evaluations: int = 6000) -> PointIdentification:
    """Fit a head / frame / base chain to ``frfs`` (keys: ``strips`` and any of ``upper_arm``,
    ``knee``). The chain's static uplift is set so that its mean force at ``speed`` (m/s) is the
    source's (force balance: the source's set-point at that speed)."""
    points = [p for p in POINT_MASS if p in frfs]
    start = identify_three_mass(frfs["strips"], source, seed=seed)
    ctx = (start.model.static_uplift, source.aero_v2, source.aero_v1, tuple(source.strips))
    x0 = np.log10([*(m.mass for m in start.model.masses), *(m.stiffness for m in start.model.masses),
                   *(max(m.damping, 1e-3) for m in start.model.masses)])
    # closed-form start of each ratio: the one that matches the magnitudes' geometric means
    r0 = [0.5 * np.mean(np.log10(np.abs(chain_point_stiffness(start.model, frfs[p].frequencies, POINT_MASS[p]))
                                 / np.abs(frfs[p].dynamic_stiffness))) for p in points if p != "strips"]
    # the strips-only search box for the chain, ratios within 1/1000-1000
    bounds = SEARCH_BOUNDS + [(-3.0, 3.0)] * len(r0)
    x = np.clip(np.concatenate([x0, r0]), [b[0] for b in bounds], [b[1] for b in bounds])
    opt = minimize(_cost, x, args=(points, frfs, ctx), method="Nelder-Mead", bounds=bounds,
                   options={"maxfev": max_evaluations, "xatol": 1e-7, "fatol": 1e-10, "adaptive": True})
    k = _model_k(opt.x, points, frfs, ctx)
    errors = {}
    for p in points:
        t = frfs[p].dynamic_stiffness
        e = np.abs(k[p]) / np.abs(t) - 1.0
        errors[p] = {"max_percent": float(np.max(np.abs(e)) * 100), "rms_percent": float(np.sqrt(np.mean(e ** 2)) * 100),
                     "max_phase_deg": float(np.max(np.abs(np.angle(k[p] / t, deg=True))))}
    chain = chain_of(opt.x[:9], *ctx, name=f"equivalent 3-mass of {source.name} (strips, upper arm, knee)")
    # the source's force balance at the run's speed (a multibody set-point may depend on it)
    chain = replace(chain, static_uplift=float(mean_contact_force(source, speed) - source.aerodynamic_force(speed)),
                    horns=source.horn_profile)
    params = {m.name: {"mass": m.mass, "stiffness": m.stiffness, "damping": m.damping} for m in chain.masses}
    ratios = {p: float(10.0 ** r) for p, r in zip([p for p in points if p != "strips"], opt.x[9:])}
    return PointIdentification(chain, params, ratios, errors, float(opt.fun), start)
