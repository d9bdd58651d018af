"""The physical laws the solvers share, each written once as a plain scalar function.

Plain Python on floats, so that both back ends take the very same code: Python calls them (the
contact modules, the co-simulations' strips), the fast solver's compiled step compiles them
(``numba.njit(law)``, ``solver/fast/``). They call no other function of their own, so that numba
compiles each alone. Exudyn's symbolic user functions cannot call Python: the dropper and bump-stop
laws there (``catenary/builder.py``, ``pantograph/lumped.py``, ``pantograph/head_suspension.py``)
are a second spelling, bound to these by ``tests/test_laws.py`` on the same inputs.

Signs: a spring's force is tension-positive (it pulls its two ends together) in u = the elongation
(or the travel of the upper end), as Exudyn's connectors report it.
"""
from __future__ import annotations


def penalty_contact(stiffness: float, exponent: float, damping: float, gap: float,
                    gap_rate: float) -> tuple[float, float]:
    """The penalty contact F = k g^e + c dg/dt (N, >= 0: it never pulls) for an interpenetration
    ``gap`` (m, > 0 in contact) and its rate (m/s), and its tangent dF/dg (N/m, 0 out of contact).
    (The tangent in the rate is ``damping`` where F > 0.)"""
    if gap <= 0.0:
        return 0.0, 0.0
    f = stiffness * (gap if exponent == 1.0 else gap ** exponent) + damping * gap_rate
    if f <= 0.0:
        return 0.0, 0.0
    return f, stiffness * (1.0 if exponent == 1.0 else exponent * gap ** (exponent - 1.0))


def tension_only(stiffness: float, damping: float, u: float, u_rate: float) -> float:
    """A dropper: the spring-damper k u + c du/dt while stretched (u > 0), nothing while slack: it
    pulls but never pushes (N, tension-positive; u = length - free length, m)."""
    return stiffness * u + damping * u_rate if u > 0.0 else 0.0


def bump_stop(stiffness: float, u: float, limit: float, side: float) -> float:
    """A bump stop: k (u - limit) once the travel u passes ``limit`` on its ``side`` (+1: above,
    -1: below), else 0 (N, tension-positive, as the link spring it acts beside)."""
    return stiffness * (u - limit) if (u - limit) * side > 0.0 else 0.0


def generalized_alpha(spectral_radius: float) -> tuple[float, float, float, float]:
    """(alpha_m, alpha_f, beta, gamma) of Arnold and Bruls' generalized-alpha for the spectral
    radius at infinity rho_inf, as Exudyn sets them (second order in time for every rho_inf in
    [0, 1]; rho_inf = 1: the trapezoidal rule, no numerical damping)."""
    r = spectral_radius
    am, af = (2 * r - 1) / (r + 1), r / (r + 1)
    gamma = 0.5 + af - am
    return am, af, 0.25 * (gamma + 0.5) ** 2, gamma


def alpha_coefficients(h: float, am: float, af: float, beta: float, gamma: float) -> tuple[float, ...]:
    """The constants of generalized-alpha's update for step h (s): (s_acc, s_a, c1, c2, h1g, hg)
    of the predictor and (ca, bq, gv) of the corrector, so that with x the acceleration at t_n+1,
    q = q* + bq x, v = v* + gv x, a = a* + ca x (bq = beta', gv = gamma' of the Newton matrix
    M + gamma' D + beta' K)."""
    ca = (1 - af) / (1 - am)
    return (af / (1 - am), am / (1 - am), h * h * (0.5 - beta), h * h * beta, h * (1 - gamma), h * gamma,
            ca, h * h * beta * ca, h * gamma * ca)


def alpha_predict(q: float, v: float, a: float, acc: float, h: float, s_acc: float, s_a: float, c1: float,
                  c2: float, h1g: float, hg: float) -> tuple[float, float, float]:
    """The generalized-alpha predictor of one coordinate: (q*, v*, a*) from its state at t_n (q, v,
    the algorithmic acceleration a, the acceleration acc) with ``alpha_coefficients``' constants."""
    a_star = acc * s_acc - s_a * a
    return a * c1 + q + h * v + c2 * a_star, a * h1g + v + hg * a_star, a_star


def alpha_correct(q_star: float, v_star: float, a_star: float, x: float, ca: float, bq: float,
                  gv: float) -> tuple[float, float, float]:
    """The state (q, v, a) at t_n+1 from the predictor's (q*, v*, a*) and the acceleration x there."""
    return q_star + bq * x, v_star + gv * x, a_star + ca * x
