"""Moving contact in 3D: a strip of real width against the 3D contact wire.

The strip lies across the track at x_s(t) (the pantograph position plus the strip's offset). The
contact point is where the wire crosses the strip's plane x = x_s: the wire's height y_w and
lateral position z_w there come from the two nodes of the element under x_s and the cable's
Hermite shape functions (six coordinates per node, :mod:`pantocat.catenary.cable3d`). On the strip
the wire runs at u = z_w - z_c(t) (z_c: the pantograph's centre line, offset and sway from the
simulation file), where the head surface has height h(u) and slope h'(u)
(:class:`~pantocat.pantograph.head3d.HeadProfile`: strip, horn, or off the bow).

Normal law as in the planar contact (:func:`~pantocat.contact.moving_contact.contact_force`):
the interpenetration normal to the surface g_n = (y_s + h(u) - y_w)/sqrt(1 + h'^2) gives
F_n = k g_n^e + c dg_n/dt >= 0. It acts along the surface normal n = (0, 1, -h')/sqrt(1 + h'^2):
on the strip (h' = 0) straight up, on a horn also sideways (outwards on the wire); friction mu F_n
drags the wire along the track. Off the bow there is no force, and the zone is recorded.

The strip's share is its vertical component on the strip's vertical coordinate (the lumped head
moves vertically); the lateral reaction goes to the car body, whose lateral motion is prescribed.
The wire's share is one ``LoadForceVector`` on a ``MarkerBodyPosition`` of the element under the
strip (its consistent nodal loads), moved once per step.
"""
from __future__ import annotations

import math
from typing import Callable

import exudyn as exu
import exudyn.itemInterface as eii

from ..catenary.cable3d import SLOPE, Y, Z, WireHandles3D, hermite
from ..config.simulation import ContactLaw
from ..config.three_d import LateralInput
from ..pantograph.base import StripHandles
from ..pantograph.head3d import OFF_BOW, HeadProfile
from .moving_contact import contact_force

_Q = exu.OutputVariableType.Coordinates
_QT = exu.OutputVariableType.Coordinates_t


class MovingContact3D:
    """One strip of width on the 3D contact wire; call :meth:`place` once per step, before it."""

    def __init__(self, mbs: exu.MainSystem, law: ContactLaw, wire: WireHandles3D, strip: StripHandles,
                 head: HeadProfile, position: Callable[[float], float], lateral: LateralInput, name: str):
        self.law, self.wire, self.strip, self.head = law, wire, strip, head
        self.position, self.lateral, self.name = position, lateral, name
        self._sn, self._sref = strip.node, strip.reference_y
        self._sc = -1 if mbs.GetNode(strip.node).get('numberOfODE2Coordinates', 0) == 1 else strip.coordinate
        self.force = (0.0, 0.0, 0.0)  # (along, vertical, lateral) N on the wire
        self.segment = -1
        self.t = 0.0
        e, s = wire.element_at(position(0.0))
        self.marker = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=e, localPosition=[s, 0.0, 0.0]))
        self.wire_load = mbs.AddLoad(eii.LoadForceVector(markerNumber=self.marker, loadVector=[0.0, 0.0, 0.0],
                                                         loadVectorUserFunction=self._on_wire,
                                                         visualization={'show': False}))
        # added after the wire load, so it is evaluated after it and reads its force
        self.strip_load = mbs.AddLoad(eii.LoadCoordinate(markerNumber=strip.marker, load=0.0,
                                                         loadUserFunction=self._on_strip, visualization={}))
        self.place(mbs, 0.0)

    def place(self, mbs: exu.MainSystem, t: float) -> None:
        """Move the contact point to x(t) (t: end of the coming step)."""
        self.t = t
        self.x = x = self.position(t)
        w = self.wire
        i, xi, length = w.segment_at(x)
        if i != self.segment:
            self.segment = i
            self.nodes = (w.nodes[i], w.nodes[i + 1])
            self._ref = [mbs.GetNodeParameter(n, 'referenceCoordinates') for n in self.nodes]
            mbs.SetMarkerParameter(self.marker, 'bodyNumber', w.elements[i])
        mbs.SetMarkerParameter(self.marker, 'localPosition', [xi * length, 0.0, 0.0])
        self.shape = hermite(xi, length)[0]
        self.zc, self.vzc = self.lateral.at(t), self.lateral.rate(t)

    def wire_kinematics(self, mbs: exu.MainSystem) -> tuple[float, float, float, float]:
        """(height m, lateral position m, vertical and lateral velocity m/s) of the wire at the strip."""
        s = self.shape
        q0, q1 = mbs.GetNodeOutput(self.nodes[0], _Q), mbs.GetNodeOutput(self.nodes[1], _Q)
        v0, v1 = mbs.GetNodeOutput(self.nodes[0], _QT), mbs.GetNodeOutput(self.nodes[1], _QT)
        r0, r1 = self._ref
        out = []
        for d in (Y, Z):
            p, sl = d, d + SLOPE
            out.append(s[0] * (r0[p] + q0[p]) + s[1] * (r0[sl] + q0[sl]) + s[2] * (r1[p] + q1[p]) + s[3] * (r1[sl] + q1[sl]))
        for d in (Y, Z):
            p, sl = d, d + SLOPE
            out.append(s[0] * v0[p] + s[1] * v0[sl] + s[2] * v1[p] + s[3] * v1[sl])
        return out[0], out[1], out[2], out[3]

    def state(self, mbs: exu.MainSystem) -> dict:
        """Contact state now: normal force, its vertical and lateral parts on the wire (N), gap (m),
        wire and strip height (m), lateral position on the strip (m) and zone."""
        yw, zw, vyw, vzw = self.wire_kinematics(mbs)
        q, v = mbs.GetNodeOutput(self._sn, _Q), mbs.GetNodeOutput(self._sn, _QT)
        if self._sc >= 0:
            q, v = q[self._sc], v[self._sc]
        ys = self._sref + q
        u = zw - self.zc
        h, dh, zone = self.head.surface(u)
        if zone == OFF_BOW:
            return dict(normal=0.0, vertical=0.0, lateral=0.0, gap=float("nan"), wire_y=yw, strip_y=ys, u=u, zone=zone)
        if dh == 0.0:
            fn = contact_force(self.law, ys + h - yw, v - vyw)
            return dict(normal=fn, vertical=fn, lateral=0.0, gap=ys + h - yw, wire_y=yw, strip_y=ys, u=u, zone=zone)
        norm = math.sqrt(1.0 + dh * dh)
        gap = (ys + h - yw) / norm
        fn = contact_force(self.law, gap, (v + dh * (vzw - self.vzc) - vyw) / norm)
        return dict(normal=fn, vertical=fn / norm, lateral=-fn * dh / norm, gap=gap, wire_y=yw, strip_y=ys, u=u,
                    zone=zone)

    def _on_wire(self, mbs, t, load):
        st = self.state(mbs)
        self.force = (self.law.friction * st["normal"], st["vertical"], st["lateral"])
        return list(self.force)

    def _on_strip(self, mbs, t, load):
        return -self.force[1]
