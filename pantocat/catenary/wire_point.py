"""A point that moves along a wire: the wire's height (and lateral position) and velocity there, and
a force applied there.

Both come from the two nodes of the element under the point and the cable's cubic Hermite shape
functions, so they work the same whether the wire is made of ANCF cable elements or is the
linearised wire model (one GenericODE2 over the wire's nodes, no elements to ask). The force is
applied as its consistent nodal loads (shape function x force on each node coordinate), which is
what a ``LoadForceVector`` on a ``MarkerBodyPosition`` of the cable element does.
"""
from __future__ import annotations

from typing import Callable

import exudyn as exu
import exudyn.itemInterface as eii

from .cable2d import hermite
from .handles import WireHandles

_Q = exu.OutputVariableType.Coordinates
_QT = exu.OutputVariableType.Coordinates_t


def _value(s, a: int, b: int, r0, q0, r1, q1) -> float:
    """A field (value coordinate a, slope coordinate b) at the point: reference plus displacement."""
    return s[0] * (r0[a] + q0[a]) + s[1] * (r0[b] + q0[b]) + s[2] * (r1[a] + q1[a]) + s[3] * (r1[b] + q1[b])


def _rate(s, a: int, b: int, v0, v1) -> float:
    return s[0] * v0[a] + s[1] * v0[b] + s[2] * v1[a] + s[3] * v1[b]


class WirePoint:
    """A point at x on ``wire``; :meth:`place` moves it (once per step), the loads follow.

    ``force``: a function ``f(mbs) -> (along, vertical[, lateral])`` (N), evaluated from the
    current state inside Newton (the contact), applied at the point as coordinate loads on the
    vertical field, on the along-track field if ``along``, and on the lateral field if the wire's
    cable has one; ``None``: the point only reads the wire.
    """

    def __init__(self, mbs: exu.MainSystem, wire: WireHandles, x: float,
                 force: Callable[[exu.MainSystem], tuple[float, ...]] | None = None, along: bool = False):
        self.wire, self._force = wire, force
        self.value = (0.0, 0.0, 0.0)  # (vertical, along the track, lateral) N, the force now applied
        self.segment = -1
        c = wire.cable
        # (index into value, field) of every field the force acts on
        fields = [(0, c.vertical)] + ([(1, c.along)] if along else []) + \
            ([(2, c.lateral)] if c.lateral is not None else [])
        self._coords = [(d, k, i) for d, f in fields for k, i in enumerate(c.shape_coordinates(f))]
        self.markers = [mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=wire.nodes[k // 2], coordinate=i))
                        for _, k, i in self._coords]
        hidden = {'show': False}
        self.loads = []
        if force is not None:
            for j, ((d, k, _), m) in enumerate(zip(self._coords, self.markers)):
                # the first load evaluates the force; the others (evaluated after it, in load order,
                # within the same residual) reuse it
                uf = self._driver if j == 0 else (lambda d, k: lambda mbs_, t, load: self.value[d] * self.shape[k])(d, k)
                self.loads.append(mbs.AddLoad(eii.LoadCoordinate(markerNumber=m, load=0.0, loadUserFunction=uf,
                                                                 visualization=hidden)))
        self.place(mbs, x)

    def _driver(self, mbs, t, load):
        f = self._force(mbs)
        self.value = (f[1], f[0], f[2] if len(f) > 2 else 0.0)
        return f[1] * self.shape[0]

    def place(self, mbs: exu.MainSystem, x: float) -> None:
        w = self.wire
        i, xi, length = w.segment_at(x)
        if i != self.segment:
            self.segment = i
            self.nodes = (w.nodes[i], w.nodes[i + 1])
            self._ref = [mbs.GetNodeParameter(n, 'referenceCoordinates') for n in self.nodes]
            for (_, k, _), m in zip(self._coords, self.markers):
                mbs.SetMarkerParameter(m, 'nodeNumber', self.nodes[k // 2])
        self.x = x
        self.shape, self.dshape, _ = hermite(xi, length)

    def _outputs(self, mbs: exu.MainSystem):
        q0, q1 = mbs.GetNodeOutput(self.nodes[0], _Q), mbs.GetNodeOutput(self.nodes[1], _Q)
        v0, v1 = mbs.GetNodeOutput(self.nodes[0], _QT), mbs.GetNodeOutput(self.nodes[1], _QT)
        return q0, q1, v0, v1

    def kinematics(self, mbs: exu.MainSystem, slope: bool = False) -> tuple[float, ...]:
        """(height m, vertical velocity m/s) of the wire at the point; with ``slope``, also dy/dx."""
        s = self.shape
        q0, q1, v0, v1 = self._outputs(mbs)
        r0, r1 = self._ref
        c = self.wire.cable
        y, vy = _value(s, c.Y, c.Y_S, r0, q0, r1, q1), _rate(s, c.Y, c.Y_S, v0, v1)
        if not slope:
            return y, vy
        d = self.dshape
        return y, vy, _value(d, c.Y, c.Y_S, r0, q0, r1, q1) / _value(d, c.X, c.X_S, r0, q0, r1, q1)

    def motion(self, mbs: exu.MainSystem) -> tuple[float, float, float, float]:
        """(height m, lateral position m, vertical and lateral velocity m/s) of the wire at the
        point; a wire without a lateral field is at z = 0."""
        s = self.shape
        q0, q1, v0, v1 = self._outputs(mbs)
        r0, r1 = self._ref
        c = self.wire.cable
        y, vy = _value(s, c.Y, c.Y_S, r0, q0, r1, q1), _rate(s, c.Y, c.Y_S, v0, v1)
        if c.lateral is None:
            return y, 0.0, vy, 0.0
        z, zs = c.lateral
        return y, _value(s, z, zs, r0, q0, r1, q1), vy, _rate(s, z, zs, v0, v1)
