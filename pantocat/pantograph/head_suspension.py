"""Head suspension of one contact strip, as Exudyn items between a support and the strip.

u is the strip's displacement relative to its support (up +), measured from the centre of the
working zone; F is the force the suspension pushes the strip up with (the support gets -F).

Mechanical spring box (``MechanicalHead``), u from the static position:
    F = F0 - k0 u - c du/dt - k_stop (u - u_up)^+ + k_stop (-u_down - u)^+

Pneumatic (``PneumaticHead``): a double-acting cylinder, cap chamber (area A1, pushes up) and
rod chamber (annulus A2 = A1 - A_rod, pushes down), both fed by one supply p_s through an
excess-flow valve; two compression springs without preload engage outside the working zone
|u| <= L/2; a hard stop at |u| = s:
    V1 = V01 + A1 u,  V2 = V02 - A2 u                                   (volumes)
    dp_i/dt = n / V_i * (p_s,abs Q_i - p_i dV_i/dt),  Q_i = G(dp_i) (p_s - p_i)   (gas in chamber i)
    G(dp) = G0 (lambda + (1 - lambda) / (1 + (dp / dp_close)^2))        (excess-flow valve)
    F = (p1 - p_atm) A1 - (p2 - p_atm) A2 - k (u - L/2)^+ + k (-L/2 - u)^+
        - k_stop (|u| - s)^+ sign(u) - c du/dt - F_c tanh(du/dt / v_eps)
With the valve shut (G = 0) the pressure equation integrates to the polytropic law
p_i V_i^n = const; with it open and slow motion both chambers stay at p_s, so the force is
p_s A_rod whatever u is inside the working zone: the near-zero stiffness of the design.

The two chamber pressures are the ODE1 coordinates of a ``NodeGenericODE1`` (an
``ObjectGenericODE1`` with a Python right-hand side that reads the piston motion from the
system, as ``ObjectConnectorHydraulicActuatorSimple`` does for oil); the force acts through a
spring-damper connector whose Python force law reads the pressures. The pressures are scaled
to bar in the state so Newton sees numbers of the same order as the mechanical ones.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import exudyn as exu
import exudyn.itemInterface as eii
from exudyn.utilities import CreateSymbolicUserFunction

from ..config.head_suspension import MechanicalHead, PneumaticHead
from ..laws import bump_stop

ATMOSPHERE = 101_325.0   # Pa
P_SCALE = 1e5            # Pa per state unit (bar)
esym = exu.symbolic
_HIDDEN = {'show': False, 'drawSize': -1.0, 'color': [-1.0] * 4}

Relative = Callable[[exu.MainSystem], tuple[float, float]]   # mbs -> (q1 - q0, its rate), m and m/s


# -- force laws as plain functions (the builders and the closed-form checks use the same code) ---
def spring_and_stop_force(h: PneumaticHead, u: float) -> float:
    """Upward force (N) of the two unpreloaded springs and the hard stop at stroke u (m)."""
    half = 0.5 * h.working_zone
    # the springs outside the working zone and the hard stop are bump stops (tension-positive)
    f = 0.0 - bump_stop(h.stiffness, u, half, 1.0) - bump_stop(h.stiffness, u, -half, -1.0)
    return f - bump_stop(h.stop_stiffness, u, h.stroke, 1.0) - bump_stop(h.stop_stiffness, u, -h.stroke, -1.0)


def volumes(h: PneumaticHead, u: float) -> tuple[float, float]:
    return h.dead_volume_cap + h.piston_area * u, h.dead_volume_rod - h.annulus_area * u


def pneumatic_force(h: PneumaticHead, u: float, u_t: float, p_cap: float, p_rod: float) -> float:
    """Upward force (N) on the strip; pressures absolute (Pa)."""
    f = (p_cap - ATMOSPHERE) * h.piston_area - (p_rod - ATMOSPHERE) * h.annulus_area
    f += spring_and_stop_force(h, u) - h.damping * u_t
    if h.friction_force > 0.0:
        f -= h.friction_force * math.tanh(u_t / h.friction_velocity)
    return f


def valve_conductance(h: PneumaticHead, dp: float) -> float:
    """m^3/(s Pa): the excess-flow valve closes as the pressure drop across it grows."""
    x = dp / h.valve_closing_pressure
    return h.orifice * (h.valve_leakage + (1.0 - h.valve_leakage) / (1.0 + x * x))


def pressure_rates(h: PneumaticHead, u: float, u_t: float, p_cap: float, p_rod: float) -> tuple[float, float]:
    """dp/dt (Pa/s) of both chambers."""
    ps = h.supply_pressure + ATMOSPHERE
    v1, v2 = volumes(h, u)
    q1 = valve_conductance(h, ps - p_cap) * (ps - p_cap)
    q2 = valve_conductance(h, ps - p_rod) * (ps - p_rod)
    n = h.polytropic_index
    return (n / v1 * (ps * q1 - p_cap * h.piston_area * u_t),
            n / v2 * (ps * q2 + p_rod * h.annulus_area * u_t))


def static_stroke(h: PneumaticHead, static_force: float) -> float:
    """Stroke u0 (m) where the suspension carries ``static_force`` (N, up) with both chambers at the
    supply pressure: the centre of the working zone if p_s A_rod balances it, else on a spring."""
    from scipy.optimize import brentq

    rest = static_force - h.supply_force   # what springs and stops must add (up +)
    # inside the working zone any stroke balances; an imbalance below the seal friction (or 0.1 %)
    # does not move the piston off the centre in reality either
    if abs(rest) <= max(h.friction_force, 1e-3 * abs(static_force)):
        return 0.0
    big = h.stroke + abs(rest) / h.stop_stiffness + 1.0
    g = lambda u: spring_and_stop_force(h, u) - rest  # noqa: E731 - decreasing in u
    if rest < 0:
        return float(brentq(g, 0.5 * h.working_zone, big, xtol=1e-12))
    return float(brentq(g, -big, -0.5 * h.working_zone, xtol=1e-12))


def static_pressures(h: PneumaticHead) -> tuple[float, float]:
    ps = h.supply_pressure + ATMOSPHERE
    return ps, ps


def sealed_force(h: PneumaticHead, u0: float, u: float) -> float:
    """Closed form: force (N) at stroke u of the chambers sealed at u0 at the supply pressure,
    polytropic law p = p0 (V0 / V)^n, plus springs and stop (quasi-static, no friction)."""
    p0 = h.supply_pressure + ATMOSPHERE
    v10, v20 = volumes(h, u0)
    v1, v2 = volumes(h, u)
    n = h.polytropic_index
    return pneumatic_force(h, u, 0.0, p0 * (v10 / v1) ** n, p0 * (v20 / v2) ** n)


# -- Exudyn items ------------------------------------------------------------------------------
@dataclass
class HeadItems:
    """What :func:`add_head_suspension` created for one strip."""

    connector: int
    u0: float                                   # m, static stroke from the centre of the working zone
    static_force: float                         # N, up, at the static state
    stroke: Callable[[exu.MainSystem], float]   # current u (m)
    force: Callable[[exu.MainSystem], float]    # current upward force on the strip (N)
    pressure_node: int | None = None            # NodeGenericODE1: (p_cap, p_rod) in bar, absolute
    pressures: Callable[[exu.MainSystem], tuple[float, float]] | None = None   # Pa, absolute


def _mechanical_law(preload: float, h: MechanicalHead):
    """Tension-positive law (the connector pulls the strip down by it): -F of the module docstring."""
    k, c, up, down, ks = h.stiffness, h.damping, h.travel_up, h.travel_down, h.stop_stiffness

    def law(mbs, t, itemNumber, deltaL, deltaL_t, stiffness, damping, force):
        f = esym.Real(-preload) + esym.Real(k) * deltaL + esym.Real(c) * deltaL_t
        f = f + esym.IfThenElse(deltaL > esym.Real(up), esym.Real(ks) * (deltaL - esym.Real(up)), esym.Real(0))
        f = f + esym.IfThenElse(deltaL < esym.Real(-down), esym.Real(ks) * (deltaL + esym.Real(down)), esym.Real(0))
        return f

    return law


def _connector(mbs, markers, kind: str, reference_length: float | None, law) -> int:
    if kind == "coordinate":
        return mbs.AddObject(eii.ObjectConnectorCoordinateSpringDamper(
            markerNumbers=list(markers), springForceUserFunction=law, visualization=_HIDDEN))
    return mbs.AddObject(eii.ObjectConnectorSpringDamper(
        markerNumbers=list(markers), referenceLength=float(reference_length), springForceUserFunction=law,
        visualization=_HIDDEN))


def add_head_suspension(mbs: exu.MainSystem, model: MechanicalHead | PneumaticHead, markers: tuple[int, int], *,
                        relative: Relative, static_force: float, keep: list, kind: str = "coordinate",
                        reference_length: float | None = None, quasi_static: bool = False) -> HeadItems:
    """Add one strip's head suspension between ``markers`` = (support, strip).

    ``kind``: ``coordinate`` (ObjectConnectorCoordinateSpringDamper between two coordinate markers,
    displacement q_strip - q_support) or ``spring`` (ObjectConnectorSpringDamper between two
    position markers along the strip's slide, ``reference_length`` = their distance in the static
    state). ``relative(mbs)`` returns that relative displacement and its rate (m, m/s), zero in the
    static state. ``static_force``: what the suspension carries up in the static state (N).
    ``quasi_static``: pneumatic chambers held at the supply pressure (for a static solve)."""
    return _BUILDERS[model.type](mbs, model, markers, relative, static_force, keep, kind, reference_length,
                                 quasi_static)


def _add_mechanical(mbs, model: MechanicalHead, markers, relative: Relative, static_force: float, keep: list,
                    kind: str, reference_length, quasi_static: bool) -> HeadItems:
    law = CreateSymbolicUserFunction(mbs, _mechanical_law(static_force, model), 'springForceUserFunction',
                                     itemTypeName='ObjectConnectorCoordinateSpringDamper' if kind == "coordinate"
                                     else 'ObjectConnectorSpringDamper')
    keep.append(law)
    con = _connector(mbs, markers, kind, reference_length, law)
    h = model

    def force_m(mbs_):
        u, u_t = relative(mbs_)
        f = static_force - h.stiffness * u - h.damping * u_t
        f -= bump_stop(h.stop_stiffness, u, h.travel_up, 1.0)
        return f - bump_stop(h.stop_stiffness, u, -h.travel_down, -1.0)

    return HeadItems(con, 0.0, static_force, lambda mbs_: relative(mbs_)[0], force_m)


def _add_pneumatic(mbs, h: PneumaticHead, markers, relative: Relative, static_force: float, keep: list, kind: str,
                   reference_length, quasi_static: bool) -> HeadItems:
    u0 = static_stroke(h, static_force)
    p0 = static_pressures(h)
    state = {"node": None}

    def pressures(mbs_) -> tuple[float, float]:
        if state["node"] is None:
            return p0
        q = mbs_.GetNodeOutput(state["node"], exu.OutputVariableType.Coordinates)
        return float(q[0]) * P_SCALE, float(q[1]) * P_SCALE

    if not quasi_static:
        node = mbs.AddNode(eii.NodeGenericODE1(referenceCoordinates=[0.0, 0.0],
                                               initialCoordinates=[p0[0] / P_SCALE, p0[1] / P_SCALE],
                                               numberOfODE1Coordinates=2, visualization=_HIDDEN))
        state["node"] = node

        def rhs(mbs_, t, itemNumber, q):
            u, u_t = relative(mbs_)
            d1, d2 = pressure_rates(h, u0 + u, u_t, q[0] * P_SCALE, q[1] * P_SCALE)
            return [d1 / P_SCALE, d2 / P_SCALE]

        keep.append(rhs)
        mbs.AddObject(eii.ObjectGenericODE1(nodeNumbers=[node], systemMatrix=[[0.0, 0.0], [0.0, 0.0]],
                                            rhsVector=[0.0, 0.0], rhsUserFunction=rhs))

    def law(mbs_, t, itemNumber, displacement, velocity, *rest):
        p1, p2 = pressures(mbs_)
        return -pneumatic_force(h, u0 + displacement, velocity, p1, p2)

    keep.append(law)
    con = _connector(mbs, markers, kind, reference_length, law)

    def force(mbs_):
        u, u_t = relative(mbs_)
        p1, p2 = pressures(mbs_)
        return pneumatic_force(h, u0 + u, u_t, p1, p2)

    return HeadItems(con, u0, static_force, lambda mbs_: u0 + relative(mbs_)[0], force,
                     state["node"], pressures)


# the builder of each head-suspension type (by its ``type``)
_BUILDERS = {"mechanical": _add_mechanical, "pneumatic": _add_pneumatic}
