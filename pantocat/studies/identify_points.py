"""An equivalent 3-mass chain fitted to a pantograph's dynamic stiffness at several points at once:
the strips, the upper arm and the knee, each the driving-point stiffness of one mass of the chain
(strips: the head, upper arm: the frame, knee: the base).

A frame point does not move as far as the equivalent mass it stands for (the knee sits near the
base pivot): each point other than the strips gets a kinematic ratio r, the point's motion over
its mass's coordinate, so that K_point = K_mass / r^2 (the same power through both). The ratios
are fitted with the chain's nine parameters, all at once: differential evolution, then
Nelder-Mead (both non-gradient). Started from the strips-only fit instead, Nelder-Mead alone
stayed 19-126 % off a known chain (the strips alone do not fix the frame and base).

Given the source's quasi-static stiffness at the strips (its static force against height), the
base spring is not fitted but follows from it (the three springs in series): FRFs from 0.5 Hz do not
see a spring of a few N/m beneath the inertia of some 15 kg (~150 N/m at 0.5 Hz), and a fitted one
(measured: 323 N/m for a pantograph whose force changes by 0.5 N per metre of height) shifts the
chain's mean force by that spring times its mean height change along the line.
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
BASE_SPRING = 5                     # index of the base spring's log10 in the chain's parameters
# N/m: the search box's softest base spring (for a flat or rising characteristic) and its stiffest
BASE_SPRING_FLOOR, BASE_SPRING_CEILING = (10.0 ** b for b in SEARCH_BOUNDS[BASE_SPRING])
GENERATIONS = 200                   # of each differential evolution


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
    static_stiffness: float | None = None     # N/m: the source's at the strips, where the base spring follows it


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


def _with_base(xf: np.ndarray, static: float | None) -> np.ndarray:
    """The chain's parameters from the fitted ones: with ``static`` (N/m) the base spring is the one
    that gives the chain that quasi-static stiffness at the head (1/K = sum of the springs' 1/k)."""
    if static is None:
        return xf
    if static <= BASE_SPRING_FLOOR:
        base = BASE_SPRING_FLOOR
    else:
        inverse = 1.0 / static - 10.0 ** -xf[3] - 10.0 ** -xf[4]
        # the head and frame springs alone softer than asked: the stiffest base spring of the search box
        base = 1.0 / inverse if inverse > 1.0 / BASE_SPRING_CEILING else BASE_SPRING_CEILING
    return np.insert(xf, BASE_SPRING, np.log10(base))


def _cost(xf, points, frfs, ctx, static=None) -> float:
    x = _with_base(xf, static)
    k = _model_k(x, points, frfs, ctx)
    total = 0.0
    for p in points:
        le = np.log(np.abs(k[p]) / np.abs(frfs[p].dynamic_stiffness))
        # the strips carry the acceptance (a max error): their worst point pushed as well
        total += float(np.mean(le ** 2)) + (0.5 * float(np.max(np.abs(le))) ** 2 if p == "strips" else 0.0)
    return total


# evolutions from different seeds, the best kept: from some seeds a single one settles in a wrong
# basin (measured on the flexible pantograph's FRFs: 2 seeds of 4 at a residual 12x the best, strips 158 % off)
STARTS = 3


def _search(bounds: list, args: tuple, seeds, maxiter: int,
            progress: Callable[[int], None] | None) -> tuple[np.ndarray, float]:
    """Differential evolution from each seed, each polished by Nelder-Mead: the best point and cost."""
    generation = iter(range(1, maxiter * len(seeds) + 1))

    def step(*_a, **_k) -> None:
        # returns None whatever progress returns: scipy stops the evolution on a true value (a
        # progress bar's update() is True whenever it redraws, which cut the fit to one generation)
        progress(next(generation, maxiter * len(seeds)))

    best = (None, np.inf)
    for s in seeds:
        de = differential_evolution(_cost, bounds, args=args, seed=s, maxiter=maxiter, tol=1e-10, polish=False,
                                    callback=step if progress else None)
        nm = minimize(_cost, de.x, args=args, method="Nelder-Mead", bounds=bounds,
                      options={"maxfev": 20000, "xatol": 1e-8, "fatol": 1e-12, "adaptive": True})
        for x, fun in ((de.x, de.fun), (nm.x, nm.fun)):
            if fun < best[1]:
                best = (x, float(fun))
    return best


def identify_from_points(frfs: dict[str, FRFResult], source: PantographModel, *, speed: float = 0.0,
                         static_stiffness: float | None = None, seed: int = 1, maxiter: int = GENERATIONS,
                         progress: Callable[[int], None] | None = None) -> PointIdentification:
    """Fit a head / frame / base chain to ``frfs`` (keys: ``strips`` and any of ``upper_arm``,
    ``knee``): differential evolution over the chain's log-parameters and the points' log-ratios,
    polished by Nelder-Mead (both non-gradient). The chain's static uplift is set so that its
    mean force at ``speed`` (m/s) is the source's (force balance: the source's set-point there).
    ``static_stiffness`` (N/m, the source's at the strips): the base spring follows from it instead
    of being fitted. The evolution starts ``STARTS`` times (seeds ``seed``, ``seed`` + 1, ...), the best kept.
    ``progress(generation)`` after each generation of the evolutions (at most ``STARTS * maxiter``)."""
    points = [p for p in POINT_MASS if p in frfs]
    ctx = (float(mean_contact_force(source, 0.0)), source.aero_v2, source.aero_v1, tuple(source.strips))
    # the strips-only search box for the chain, ratios within 1/1000-1000
    bounds = SEARCH_BOUNDS + [(-3.0, 3.0)] * (len(points) - 1)
    if static_stiffness is not None:
        del bounds[BASE_SPRING]
    args = (points, frfs, ctx, static_stiffness)
    xf, residual = _search(bounds, args, range(seed, seed + STARTS), maxiter, progress)
    x = _with_base(xf, static_stiffness)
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
    return PointIdentification(chain, params, ratios, errors, residual, static_stiffness)
