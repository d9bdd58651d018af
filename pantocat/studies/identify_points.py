"""An equivalent 3-mass chain fitted to a pantograph's dynamic stiffness at several points at once:
the strips, the upper arm and the knee, each the driving-point stiffness of one mass of the chain
(strips: the head, upper arm: the frame, knee: the base).

A frame point does not move as far as the equivalent mass it stands for (the knee sits near the
base pivot): each point other than the strips gets a kinematic ratio r, the point's motion over
its mass's coordinate, so that K_point = K_mass / r^2 (the same power through both). The ratios
are fitted with the chain's nine parameters, all at once: differential evolution, then
Nelder-Mead (both non-gradient). Started from the strips-only fit instead, Nelder-Mead alone
stayed 19-126 % off a known chain (the strips alone do not fix the frame and base).
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Callable

import numpy as np
from scipy.optimize import differential_evolution, minimize

from ..config.pantograph import LumpedPantograph, PantographModel
from ..pantograph import mean_contact_force
from ..pantograph.lumped import chain_matrices
from .frf import FRFResult
from .identify import SEARCH_BOUNDS, chain_of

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


def _chain_z(x: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Dynamic stiffness matrices (per frequency) of the 3-mass chain of log-parameters x[:9]
    (``chain_matrices``' layout, written out: the fit evaluates it tens of thousands of times)."""
    m, k, c = 10.0 ** x[0:3], 10.0 ** x[3:6], 10.0 ** x[6:9]
    kk = np.array([[k[0], -k[0], 0.0], [-k[0], k[0] + k[1], -k[1]], [0.0, -k[1], k[1] + k[2]]])
    cc = np.array([[c[0], -c[0], 0.0], [-c[0], c[0] + c[1], -c[1]], [0.0, -c[1], c[1] + c[2]]])
    return kk[None] + 1j * w[:, None, None] * cc[None] - w[:, None, None] ** 2 * np.diag(m)[None]


def _model_k(x: np.ndarray, points: list[str], frfs: dict[str, FRFResult], ctx=None) -> dict[str, np.ndarray]:
    """Each point's stiffness: 1 / (Z^-1)_ii (the driving-point compliance, the others free) over r^2."""
    ratios = dict(zip(points[1:], 10.0 ** x[9:]))
    out = {}
    for p in points:
        zi = np.linalg.inv(_chain_z(x, 2 * np.pi * frfs[p].frequencies))
        i = POINT_MASS[p]
        out[p] = 1.0 / zi[:, i, i] / ratios.get(p, 1.0) ** 2
    return out


def _cost(x, points, frfs, ctx) -> float:
    k = _model_k(x, points, frfs, ctx)
    total = 0.0
    for p in points:
        le = np.log(np.abs(k[p]) / np.abs(frfs[p].dynamic_stiffness))
        # the strips carry the acceptance (a max error): their worst point pushed as well
        total += float(np.mean(le ** 2)) + (0.5 * float(np.max(np.abs(le))) ** 2 if p == "strips" else 0.0)
    return total


def identify_from_points(frfs: dict[str, FRFResult], source: PantographModel, *, speed: float = 0.0,
                         seed: int = 1, maxiter: int = 200,
                         progress: Callable[[int], None] | None = None) -> PointIdentification:
    """Fit a head / frame / base chain to ``frfs`` (keys: ``strips`` and any of ``upper_arm``,
    ``knee``): differential evolution over the chain's log-parameters and the points' log-ratios,
    polished by Nelder-Mead (both non-gradient). The chain's static uplift is set so that its
    mean force at ``speed`` (m/s) is the source's (force balance: the source's set-point there).
    ``progress(generation)`` after each generation of the evolution (at most ``maxiter``)."""
    points = [p for p in POINT_MASS if p in frfs]
    ctx = (float(mean_contact_force(source, 0.0)), source.aero_v2, source.aero_v1, tuple(source.strips))
    # the strips-only search box for the chain, ratios within 1/1000-1000
    bounds = SEARCH_BOUNDS + [(-3.0, 3.0)] * (len(points) - 1)
    args = (points, frfs, ctx)
    generation = iter(range(1, maxiter + 1))

    def step(*_a, **_k) -> None:
        # returns None whatever progress returns: scipy stops the evolution on a true value (a
        # progress bar's update() is True whenever it redraws, which cut the fit to one generation)
        progress(next(generation, maxiter))

    de = differential_evolution(_cost, bounds, args=args, seed=seed, maxiter=maxiter, tol=1e-10, polish=False,
                                callback=step if progress else None)
    nm = minimize(_cost, de.x, args=args, method="Nelder-Mead", bounds=bounds,
                  options={"maxfev": 20000, "xatol": 1e-8, "fatol": 1e-12, "adaptive": True})
    x = nm.x if nm.fun < de.fun else de.x
    k = _model_k(x, points, frfs, ctx)
    errors = {}
    for p in points:
        t = frfs[p].dynamic_stiffness
        e = np.abs(k[p]) / np.abs(t) - 1.0
        errors[p] = {"max_percent": float(np.max(np.abs(e)) * 100), "rms_percent": float(np.sqrt(np.mean(e ** 2)) * 100),
                     "max_phase_deg": float(np.max(np.abs(np.angle(k[p] / t, deg=True))))}
    chain = chain_of(x[:9], *ctx, name=f"equivalent 3-mass of {source.name} ({', '.join(points)})")
    # the source's force balance at the run's speed (a multibody set-point may depend on it)
    chain = replace(chain, static_uplift=float(mean_contact_force(source, speed) - source.aerodynamic_force(speed)),
                    horns=source.horn_profile)
    params = {m.name: {"mass": m.mass, "stiffness": m.stiffness, "damping": m.damping} for m in chain.masses}
    ratios = {p: float(10.0 ** r) for p, r in zip(points[1:], x[9:])}
    return PointIdentification(chain, params, ratios, errors, float(min(nm.fun, de.fun)))
