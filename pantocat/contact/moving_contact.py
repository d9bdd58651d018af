"""Moving penalty contact between a contact strip and the contact wire.

The contact point runs along the wire at train speed. Each step it is placed on the element that
holds x(t); within the step the normal force F = k g^e + c dg/dt (g: interpenetration, F >= 0, so
contact loss is real) and the Coulomb friction mu F are evaluated from the current state in load
user functions: equal and opposite on the strip and the wire, the wire's share distributed through
its shape functions (:class:`~pantocat.catenary.wire_point.WirePoint`). The loads are not in Newton's Jacobian; with 1 ms
steps the inertia term m/(beta h^2) ~ 3e7 N/m dwarfs k = 5e4 N/m, so Newton still converges in a
few iterations.
"""
from __future__ import annotations

from typing import Callable

import exudyn as exu
import exudyn.itemInterface as eii

from ..catenary.handles import WireHandles
from ..catenary.wire_point import WirePoint
from ..config.simulation import ContactLaw
from ..laws import penalty_contact
from ..pantograph.base import StripHandles

_Q = exu.OutputVariableType.Coordinates
_QT = exu.OutputVariableType.Coordinates_t


def contact_force(law: ContactLaw, gap: float, gap_rate: float) -> float:
    """Normal force (N, >= 0) for an interpenetration ``gap`` (m, > 0 in contact) and its rate."""
    return penalty_contact(law.stiffness, law.exponent, law.damping, gap, gap_rate)[0]


def static_penetration(law: ContactLaw, force: float) -> float:
    """Interpenetration (m) at which the contact carries ``force`` at rest."""
    return (force / law.stiffness) ** (1.0 / law.exponent) if force > 0 else 0.0


class MovingContact:
    """One strip on the contact wire; call :meth:`place` once per step, before it."""

    def __init__(self, mbs: exu.MainSystem, law: ContactLaw, wire: WireHandles, strip: StripHandles,
                 position: Callable[[float], float], name: str):
        self.law, self.wire, self.strip, self.position, self.name = law, wire, strip, position, name
        self.x = position(0.0)
        self._sn, self._sref = strip.node, strip.reference_y
        self._sc = -1 if mbs.GetNode(strip.node).get('numberOfODE2Coordinates', 0) == 1 else strip.coordinate
        self.force = 0.0
        self.point = WirePoint(mbs, wire, self.x, force=self._on_wire, along=law.friction != 0.0)
        # added after the wire loads, so it is evaluated after them and reads their force
        self.strip_load = mbs.AddLoad(eii.LoadCoordinate(markerNumber=strip.marker, load=0.0,
                                                         loadUserFunction=self._on_strip, visualization={}))

    def place(self, mbs: exu.MainSystem, t: float) -> None:
        """Move the contact point to x(t) (t: end of the coming step)."""
        self.x = self.position(t)
        self.point.place(mbs, self.x)

    def state(self, mbs: exu.MainSystem) -> tuple[float, float, float, float]:
        """(normal force N, gap m, wire height m, strip height m) in the current state."""
        yw, vw = self.point.kinematics(mbs)
        q, v = mbs.GetNodeOutput(self._sn, _Q), mbs.GetNodeOutput(self._sn, _QT)
        if self._sc >= 0:  # a node with one coordinate returns a float
            q, v = q[self._sc], v[self._sc]
        ys = self._sref + q
        gap = ys - yw
        return contact_force(self.law, gap, v - vw), gap, yw, ys

    def _on_wire(self, mbs) -> tuple[float, float]:
        f = self.force = self.state(mbs)[0]
        return self.law.friction * f, f  # the strip drags the wire forward and pushes it up

    def _on_strip(self, mbs, t, load):
        return -self.force
