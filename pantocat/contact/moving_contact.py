"""Moving penalty contact between a contact strip and the contact wire, planar and 3D.

The contact point runs along the wire at train speed. Each step it is placed on the element that
holds x(t) (the strip's plane x = x_s); within the step the normal force and the Coulomb friction
mu F_n are evaluated from the current state in load user functions: equal and opposite on the strip
and the wire, the wire's share distributed through the cable's shape functions as coordinate
loads (:class:`~pantocat.catenary.wire_point.WirePoint`), on the vertical field, the along-track
field (friction) and, on a cable with one, the lateral field. The loads are not in Newton's
Jacobian; with 1 ms steps the inertia term m/(beta h^2) ~ 3e7 N/m dwarfs k = 5e4 N/m, so Newton
still converges in a few iterations.

On a wire with a lateral field the strip has a real width: the wire runs at u = z_w - z_c(t) on it
(z_c: the pantograph's centre line, offset and sway from the simulation file), where the head
surface has height h(u) and slope h'(u) (:class:`~pantocat.pantograph.head3d.HeadProfile`: strip,
horn, or off the bow). The interpenetration normal to the surface g_n = (y_s + h(u) - y_w)/sqrt(1 + h'^2)
gives F_n = k g_n^e + c dg_n/dt >= 0 along the surface normal n = (0, 1, -h')/sqrt(1 + h'^2): on the
strip (h' = 0) straight up, on a horn also sideways (outwards on the wire). Off the bow there is no
force, and the zone is recorded. The strip's share is the vertical component on the strip's
vertical coordinate; the lateral reaction goes to the car body, whose lateral motion is prescribed.
A planar wire is a 3D one at z = 0 under a flat strip (:data:`FLAT`, h = h' = 0): the same law.
"""
from __future__ import annotations

import math
from typing import Callable, NamedTuple

import exudyn as exu
import exudyn.itemInterface as eii

from ..catenary.handles import WireHandles
from ..catenary.wire_point import WirePoint
from ..config.simulation import ContactLaw
from ..config.three_d import LateralInput
from ..laws import penalty_contact
from ..pantograph.base import StripHandles
from ..pantograph.head3d import OFF_BOW, HeadProfile

_Q = exu.OutputVariableType.Coordinates
_QT = exu.OutputVariableType.Coordinates_t
FLAT = HeadProfile(math.inf, 0.0)  # the planar strip: flat, no edge
_CENTRED = LateralInput()


def contact_force(law: ContactLaw, gap: float, gap_rate: float) -> float:
    """Normal force (N, >= 0) for an interpenetration ``gap`` (m, > 0 in contact) and its rate."""
    return penalty_contact(law.stiffness, law.exponent, law.damping, gap, gap_rate)[0]


def static_penetration(law: ContactLaw, force: float) -> float:
    """Interpenetration (m) at which the contact carries ``force`` at rest."""
    return (force / law.stiffness) ** (1.0 / law.exponent) if force > 0 else 0.0


class ContactState(NamedTuple):
    """The contact now: forces on the wire (N), gap (m), heights (m), where the wire runs on the head."""

    normal: float
    vertical: float
    lateral: float
    gap: float
    wire_y: float
    strip_y: float
    u: float        # m, lateral position on the strip from the pantograph's centre line
    zone: int       # pantograph.head3d: ON_STRIP, ON_HORN, OFF_BOW


class HeadContact(NamedTuple):
    """The contact of a strip's head surface with the wire: forces on the wire (N), where it runs."""

    normal: float
    vertical: float
    lateral: float
    gap: float  # m, normal to the head surface (nan off the bow)
    u: float    # m, on the strip from the pantograph's centre line
    zone: int   # pantograph.head3d: ON_STRIP, ON_HORN, OFF_BOW


def head_contact(law: ContactLaw, head: HeadProfile, ys: float, vs: float, yw: float, zw: float,
                 vyw: float, vzw: float, zc: float, vzc: float) -> HeadContact:
    """The contact law on the head (the module's docstring) on given states: strip height ys and
    velocity vs, wire height yw, lateral position zw and their material velocities vyw, vzw,
    centre line zc, vzc. The gap normal to the head surface h(u) at u = zw - zc, its force along
    the surface normal, nothing off the bow. The one home of the law: the monolithic contact and
    both sides of the co-simulations call it."""
    u = zw - zc
    h, dh, zone = head.surface(u)
    if zone == OFF_BOW:
        return HeadContact(0.0, 0.0, 0.0, float("nan"), u, zone)
    if dh == 0.0:  # on the strip (and every planar contact): the vertical gap, bit for bit
        gap = ys + h - yw
        fn = contact_force(law, gap, vs - vyw)
        return HeadContact(fn, fn, 0.0, gap, u, zone)
    norm = math.sqrt(1.0 + dh * dh)
    gap = (ys + h - yw) / norm
    fn = contact_force(law, gap, (vs + dh * (vzw - vzc) - vyw) / norm)
    return HeadContact(fn, fn / norm, -fn * dh / norm, gap, u, zone)


class MovingContact:
    """One strip on the contact wire; call :meth:`place` once per step, before it. ``head``: the
    strip's surface across the track (3D; default flat), ``lateral``: the pantograph's centre line."""

    def __init__(self, mbs: exu.MainSystem, law: ContactLaw, wire: WireHandles, strip: StripHandles,
                 position: Callable[[float], float], name: str, head: HeadProfile = FLAT,
                 lateral: LateralInput = _CENTRED):
        self.law, self.wire, self.strip, self.position, self.name = law, wire, strip, position, name
        self.head, self.lateral = head, lateral
        self.x = position(0.0)
        self.t, self.zc, self.vzc = 0.0, lateral.at(0.0), lateral.rate(0.0)
        self._sn, self._sref = strip.node, strip.reference_y
        self._sc = -1 if mbs.GetNode(strip.node).get('numberOfODE2Coordinates', 0) == 1 else strip.coordinate
        self.force = 0.0  # N, vertical, on the wire
        self.point = WirePoint(mbs, wire, self.x, force=self._on_wire, along=law.friction != 0.0)
        # added after the wire loads, so it is evaluated after them and reads their force
        self.strip_load = mbs.AddLoad(eii.LoadCoordinate(markerNumber=strip.marker, load=0.0,
                                                         loadUserFunction=self._on_strip, visualization={}))

    def place(self, mbs: exu.MainSystem, t: float) -> None:
        """Move the contact point to x(t) (t: end of the coming step)."""
        self.t = t
        self.x = self.position(t)
        self.point.place(mbs, self.x)
        self.zc, self.vzc = self.lateral.at(t), self.lateral.rate(t)

    def state(self, mbs: exu.MainSystem) -> ContactState:
        """The contact in the current state."""
        yw, zw, vyw, vzw = self.point.motion(mbs)
        q, v = mbs.GetNodeOutput(self._sn, _Q), mbs.GetNodeOutput(self._sn, _QT)
        if self._sc >= 0:  # a node with one coordinate returns a float
            q, v = q[self._sc], v[self._sc]
        ys = self._sref + q
        c = head_contact(self.law, self.head, ys, v, yw, zw, vyw, vzw, self.zc, self.vzc)
        return ContactState(c.normal, c.vertical, c.lateral, c.gap, yw, ys, c.u, c.zone)

    def _on_wire(self, mbs) -> tuple[float, float, float]:
        st = self.state(mbs)
        self.force = st.vertical
        # the strip drags the wire forward, pushes it up (and sideways on a horn)
        return self.law.friction * st.normal, st.vertical, st.lateral

    def _on_strip(self, mbs, t, load):
        return -self.force
