"""Timoshenko beam theory for the validation of the flexible bodies (theory, not an FE model).

Bending in one plane with deflection w(x) and section rotation psi(x):
    rho A w_tt = kGA (w'' - psi'),      rho I psi_tt = EI psi'' + kGA (w' - psi)
Harmonic motion with w ~ exp(lambda x): the dispersion relation
    kGA EI mu^2 + omega^2 (kGA rho I + rho A EI) mu + rho A omega^2 (rho I omega^2 - kGA) = 0,   mu = lambda^2
has one positive root a^2 and one negative root -b^2 below the cut-off omega^2 = kGA / (rho I), so
    w = C1 cosh(a x) + C2 sinh(a x) + C3 cos(b x) + C4 sin(b x)
and psi follows from the first equation, psi' = w'' + (rho A omega^2 / kGA) w. Boundary conditions:
clamped w = psi = 0; free bending moment EI psi' = 0 and shear force kGA (w' - psi) = 0. The
natural frequencies are the roots of the 4 x 4 determinant, found by a scan and ``brentq``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq


@dataclass(frozen=True)
class Beam:
    length: float     # m
    EI: float         # N m^2
    kGA: float        # N, shear stiffness with the shear coefficient
    rhoA: float       # kg/m
    rhoI: float       # kg m, rotary inertia per length


def tube(length: float, outer_d: float, inner_d: float, E: float, nu: float, rho: float) -> Beam:
    """A circular tube; shear coefficient of Cowper (1966) for a hollow circular section."""
    ro, ri = outer_d / 2, inner_d / 2
    area, inertia = np.pi * (ro ** 2 - ri ** 2), np.pi / 4 * (ro ** 4 - ri ** 4)
    m = ri / ro
    kappa = 6 * (1 + nu) * (1 + m ** 2) ** 2 / ((7 + 6 * nu) * (1 + m ** 2) ** 2 + (20 + 12 * nu) * m ** 2)
    return Beam(length, E * inertia, kappa * E / (2 * (1 + nu)) * area, rho * area, rho * inertia)


def _wavenumbers(b: Beam, omega: float) -> tuple[float, float]:
    w2 = omega ** 2
    c2, c1, c0 = b.kGA * b.EI, w2 * (b.kGA * b.rhoI + b.rhoA * b.EI), b.rhoA * w2 * (b.rhoI * w2 - b.kGA)
    disc = np.sqrt(c1 ** 2 - 4 * c2 * c0)
    return np.sqrt((-c1 + disc) / (2 * c2)), np.sqrt((c1 + disc) / (2 * c2))


def _rows(b: Beam, omega: float, x: float, end: str) -> np.ndarray:
    """Two boundary-condition rows at ``x`` for the coefficients C1..C4."""
    a, bb = _wavenumbers(b, omega)
    k = b.rhoA * omega ** 2 / b.kGA
    ch, sh, c, s = np.cosh(a * x), np.sinh(a * x), np.cos(bb * x), np.sin(bb * x)
    pa, pb = a + k / a, -bb + k / bb            # psi = pa sinh / pa cosh / pb sin / -pb cos
    w = np.array([ch, sh, c, s])
    psi = np.array([pa * sh, pa * ch, pb * s, -pb * c])
    if end == "clamped":
        return np.array([w, psi])
    dpsi = np.array([pa * a * ch, pa * a * sh, pb * bb * c, pb * bb * s])
    dw = np.array([a * sh, a * ch, -bb * s, bb * c])
    return np.array([b.EI * dpsi, b.kGA * (dw - psi)])


def _det(b: Beam, omega: float, ends: tuple[str, str]) -> float:
    m = np.vstack([_rows(b, omega, 0.0, ends[0]), _rows(b, omega, b.length, ends[1])])
    m /= np.abs(m).max(axis=1, keepdims=True)
    return float(np.linalg.det(m))


def frequencies(b: Beam, ends: tuple[str, str], count: int, f_max: float) -> list[float]:
    """The first ``count`` bending frequencies (Hz) below ``f_max`` for ends ('free'|'clamped')."""
    grid = np.linspace(1e-3 * f_max, f_max, 4000) * 2 * np.pi
    vals = [_det(b, w, ends) for w in grid]
    roots = [brentq(lambda w: _det(b, w, ends), w0, w1, xtol=1e-10)
             for w0, w1, v0, v1 in zip(grid, grid[1:], vals, vals[1:]) if v0 * v1 < 0]
    return [r / (2 * np.pi) for r in roots[:count]]


def tip_deflection(b: Beam, force: float) -> float:
    """Cantilever under a tip force (m): bending plus shear, P L^3 / (3 EI) + P L / kGA."""
    return force * b.length ** 3 / (3 * b.EI) + force * b.length / b.kGA
