"""A point that moves along a wire: the wire's height and velocity there, and a force applied there.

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


class WirePoint:
    """A point at x on ``wire``; :meth:`place` moves it (once per step), the loads follow.

    ``force``: a function ``f(mbs) -> (fx, fy)``, evaluated from the current state inside Newton
    (the contact), applied at the point; ``None``: the point only reads the wire.
    """

    def __init__(self, mbs: exu.MainSystem, wire: WireHandles, x: float,
                 force: Callable[[exu.MainSystem], tuple[float, float]] | None = None, along: bool = False):
        self.wire, self._force = wire, force
        self.value = (0.0, 0.0)  # (vertical, along the track) N, the force now applied
        self.segment = -1
        c = wire.cable
        dirs = (c.shape_coordinates(c.vertical), c.shape_coordinates(c.along)) if along else \
            (c.shape_coordinates(c.vertical),)
        self._coords = [(d, k, c) for d, cs in enumerate(dirs) for k, c in enumerate(cs)]
        self.markers = [mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=wire.nodes[k // 2], coordinate=c))
                        for _, k, c in self._coords]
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
        fx, fy = self._force(mbs)
        self.value = (fy, fx)
        return fy * self.shape[0]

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

    def kinematics(self, mbs: exu.MainSystem, slope: bool = False) -> tuple[float, ...]:
        """(height m, vertical velocity m/s) of the wire at the point; with ``slope``, also dy/dx."""
        s = self.shape
        q0, q1 = mbs.GetNodeOutput(self.nodes[0], _Q), mbs.GetNodeOutput(self.nodes[1], _Q)
        v0, v1 = mbs.GetNodeOutput(self.nodes[0], _QT), mbs.GetNodeOutput(self.nodes[1], _QT)
        r0, r1 = self._ref
        c = self.wire.cable
        Y, YS = c.Y, c.Y_S
        y = (s[0] * (r0[Y] + q0[Y]) + s[1] * (r0[YS] + q0[YS]) + s[2] * (r1[Y] + q1[Y]) + s[3] * (r1[YS] + q1[YS]))
        vy = s[0] * v0[Y] + s[1] * v0[YS] + s[2] * v1[Y] + s[3] * v1[YS]
        if not slope:
            return y, vy
        d = self.dshape
        X, XS = c.X, c.X_S
        dy = d[0] * (r0[Y] + q0[Y]) + d[1] * (r0[YS] + q0[YS]) + d[2] * (r1[Y] + q1[Y]) + d[3] * (r1[YS] + q1[YS])
        dx = d[0] * (r0[X] + q0[X]) + d[1] * (r0[XS] + q0[XS]) + d[2] * (r1[X] + q1[X]) + d[3] * (r1[XS] + q1[XS])
        return y, vy, dy / dx
