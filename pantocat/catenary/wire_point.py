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

from .builder import WireHandles

_Q = exu.OutputVariableType.Coordinates
_QT = exu.OutputVariableType.Coordinates_t
# NodePoint2DSlope1 coordinates: x, y, dx/ds, dy/ds; Hermite shape k acts on node k // 2,
# on the position (k even) or the slope (k odd) coordinate
_Y = (1, 3, 1, 3)
_X = (0, 2, 0, 2)


def hermite(xi, length):
    """Shape functions of the 2D ANCF cable at xi in [0, 1] and their first and second derivatives
    d/dxi: three 4-tuples. Works on floats (the hot path) and on broadcasting numpy arrays."""
    x2, x3 = xi * xi, xi * xi * xi
    s = (1 - 3 * x2 + 2 * x3, length * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, length * (-x2 + x3))
    ds = (-6 * xi + 6 * x2, length * (1 - 4 * xi + 3 * x2), 6 * xi - 6 * x2, length * (-2 * xi + 3 * x2))
    dds = (-6 + 12 * xi, length * (-4 + 6 * xi), 6 - 12 * xi, length * (-2 + 6 * xi))
    return s, ds, dds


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
        dirs = (_Y, _X) if along else (_Y,)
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
        y = (s[0] * (r0[1] + q0[1]) + s[1] * (r0[3] + q0[3]) + s[2] * (r1[1] + q1[1]) + s[3] * (r1[3] + q1[3]))
        vy = s[0] * v0[1] + s[1] * v0[3] + s[2] * v1[1] + s[3] * v1[3]
        if not slope:
            return y, vy
        d = self.dshape
        dy = d[0] * (r0[1] + q0[1]) + d[1] * (r0[3] + q0[3]) + d[2] * (r1[1] + q1[1]) + d[3] * (r1[3] + q1[3])
        dx = d[0] * (r0[0] + q0[0]) + d[1] * (r0[2] + q0[2]) + d[2] * (r1[0] + q1[0]) + d[3] * (r1[2] + q1[2])
        return y, vy, dy / dx
