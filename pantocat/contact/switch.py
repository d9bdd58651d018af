"""Contacts at a switch: any wire with any strip and any horn of a 3D head, several at once.

A head is a set of :class:`~pantocat.contact.tube.Tube` surfaces in the frame of its strip (x along,
y up from the strip's top, z lateral from the bow's centre line): each strip a capsule with rounded
ends, each horn a tube around its centreline from the strip end down to its tip (the horn's top
surface as ``pantograph/head3d.py`` draws it; the tube hangs ``tube_radius`` below it).

:class:`CableContact` is one (wire element, surface) pair on a 3D ANCF cable: once per step
:meth:`CableContact.place` finds the wire's closest element and parameter to the surface near the
strip's plane x = x_s(t); within the step a ``LoadForceVector`` on a ``MarkerBodyPosition``
re-targeted to that material point applies the force of ``tube.tube_force``, evaluated from the
current state (wire point and velocity from its nodes, the surface moving with the strip). The
strip takes the vertical part through its coordinate load; the along-track and lateral parts go to
the car body, whose motion is prescribed. A rigid wire (the main wire held straight) pushes the
strip only. Loads are not in Newton's Jacobian: at 0.5 ms the wire's m/(beta h^2) ~ 1e7 N/m per
element dwarfs a horn's 5e5 N/m.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from ..catenary.cable2d import hermite
from .tube import Closest, HermiteSegment, Tube, closest, point_on_segment, strip_capsule, tube_force

_Q = exu.OutputVariableType.Coordinates
_QT = exu.OutputVariableType.Coordinates_t


def head_surfaces(strip_length: float, end_radius: float, strip_law, horns) -> list[Tube]:
    """The strip capsule and (if ``horns``) the left and right horn tubes of one strip, in the
    strip's frame: the strip's top at y = 0, its centre at z = 0."""
    out = [strip_capsule("strip", (0.0, 0.0, 0.0), strip_length / 2, end_radius, strip_law)]
    if horns is None:
        return out
    r = horns.tube_radius
    for name, s in (("horn_left", -1.0), ("horn_right", 1.0)):
        inner, tip = (0.0, -r, s * strip_length / 2), (0.0, -horns.drop - r, s * horns.bow_width / 2)
        out.append(Tube(name, (inner, tip), r, horns.contact))
    return out


@dataclass
class StripFrame:
    """Where a strip is: x_s(t) = x0 + v t along the track, its top at height ``height(mbs)``."""

    x0: float
    speed: float
    handle: object        # StripHandles: .height(mbs) -> (y, vy)

    def origin(self, mbs, t: float) -> tuple[np.ndarray, np.ndarray]:
        y, vy = self.handle.height(mbs)
        return np.array([self.x0 + self.speed * t, y, 0.0]), np.array([self.speed, vy, 0.0])

    def place(self, surface: Tube, mbs, t: float):
        """The surface where the strip is now, and the velocity (m/s) of its points (one for all)."""
        origin, rate = self.origin(mbs, t)
        return _moved(surface, origin), lambda p: rate


@dataclass
class BodyFrame:
    """Surfaces fixed on a pantograph body (a horn on the bow): their points given in the frame of
    an anchor (``anchor.pose(mbs)``: position, velocity, rotation matrix, angular velocity), the
    pantograph at x = 0 of the system while the train moves at ``speed``: p = P + R p_local + v t e_x."""

    speed: float
    anchor: object        # pantograph.horns.HornAnchor
    x0: float = 0.0       # m, the anchor's place on the track at t = 0 minus its system x

    def place(self, surface: Tube, mbs, t: float):
        pos, vel, rot, omega = self.anchor.pose(mbs)
        shift = np.array([self.x0 + self.speed * t, 0.0, 0.0])
        pts = tuple(tuple(pos + rot @ np.asarray(q) + shift) for q in surface.points)
        base = pos + shift

        def velocity(p):
            return vel + np.cross(omega, np.asarray(p) - base) + np.array([self.speed, 0.0, 0.0])
        return Tube(surface.name, pts, surface.radius, surface.law), velocity

    def lever(self, mbs, t: float, point: np.ndarray) -> np.ndarray:
        """From the anchor to a point (m): the torque arm of a force there."""
        pos = self.anchor.pose(mbs)[0]
        return np.asarray(point) - pos - np.array([self.x0 + self.speed * t, 0.0, 0.0])


def _moved(tube: Tube, origin: np.ndarray) -> Tube:
    return Tube(tube.name, tuple(tuple(np.asarray(p) + origin) for p in tube.points), tube.radius, tube.law)


def horn_tubes(anchor, horns) -> list[Tube]:
    """The horn tubes of a multibody bow in the anchor's frame: each hangs ``tube_radius`` below its
    polyline (the horn's top surface; the anchor's frame is the bow's, y up at the static start)."""
    r = horns.tube_radius
    return [Tube(name, tuple(tuple(p - np.array([0.0, r, 0.0])) for p in line), r, horns.contact)
            for name, line in anchor.local.items()]


@dataclass
class CableWire:
    """A 3D ANCF cable: its element numbers, nodes and element lengths, read from the system."""

    elements: list[int]
    nodes: list[int]
    lengths: list[float]
    radius: float
    refs: np.ndarray | None = None     # (nodes, 6) reference coordinates
    index: np.ndarray | None = None    # (nodes, 6) their indices in the system's ODE2 coordinates

    def bind(self, mbs) -> None:
        self.refs = np.array([mbs.GetNodeParameter(n, 'referenceCoordinates') for n in self.nodes], float)
        self.index = np.array([mbs.GetNodeODE2Index(n) + np.arange(6) for n in self.nodes])

    def state(self, mbs) -> tuple[np.ndarray, np.ndarray]:
        """Current nodal coordinates (positions and slopes) and their rates, (nodes, 6) each: one
        read of the system's vectors (also inside Newton: the current iterate)."""
        sd = mbs.systemData
        return self.refs + np.asarray(sd.GetODE2Coordinates())[self.index], \
            np.asarray(sd.GetODE2Coordinates_t())[self.index]

    def segment(self, mbs, e: int, state=None) -> tuple[HermiteSegment, np.ndarray, np.ndarray]:
        """Element ``e`` as a Hermite curve, and its nodes' velocities (6 each)."""
        q, v = state if state is not None else self.state(mbs)
        return HermiteSegment(q[e, :3], q[e, 3:], q[e + 1, :3], q[e + 1, 3:], self.lengths[e]), v[e], v[e + 1]

    def element_at(self, q: np.ndarray, x: float) -> int:
        """The element whose current nodes bracket x along the track."""
        return int(np.clip(np.searchsorted(q[:, 0], x) - 1, 0, len(self.elements) - 1))

    def point_velocity(self, e: int, xi: float, v0: np.ndarray, v1: np.ndarray) -> np.ndarray:
        s = hermite(xi, self.lengths[e])[0]
        return s[0] * v0[:3] + s[1] * v0[3:] + s[2] * v1[:3] + s[3] * v1[3:]


@dataclass
class ContactRecord:
    """What a contact did in the step: force on the wire (N), gap (m), the closest pair."""

    force: np.ndarray = field(default_factory=lambda: np.zeros(3))
    normal_force: float = 0.0
    gap: float = math.inf
    where: Closest | None = None


class CableContact:
    """One surface of a strip's head against a 3D ANCF cable."""

    def __init__(self, mbs, wire: CableWire, surface: Tube, frame: StripFrame, name: str):
        self.wire, self.surface, self.frame, self.name = wire, surface, frame, name
        self.element, self.xi, self.segment = 0, 0.5, 0
        self.now = ContactRecord()
        self.marker = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=wire.elements[0], localPosition=[0.0, 0, 0]))
        self.load = mbs.AddLoad(eii.LoadForceVector(markerNumber=self.marker, loadVector=[0.0, 0.0, 0.0],
                                                    loadVectorUserFunction=self._load, visualization={'show': False}))

    def place(self, mbs, t: float) -> None:
        """Once per step: the closest element and parameter near the strip's plane."""
        tube, _ = self.frame.place(self.surface, mbs, t)
        state = self.wire.state(mbs)
        e0 = self.wire.element_at(state[0], float(np.mean([p[0] for p in tube.points])))
        best = None
        for e in range(max(0, e0 - 1), min(len(self.wire.elements), e0 + 2)):
            c = closest(self.wire.segment(mbs, e, state)[0], tube)
            if best is None or c.distance < best[1].distance:
                best = (e, c)
        self.element, self.xi, self.segment = best[0], best[1].xi, best[1].segment
        mbs.SetMarkerParameter(self.marker, 'bodyNumber', self.wire.elements[self.element])
        mbs.SetMarkerParameter(self.marker, 'localPosition', [self.xi * self.wire.lengths[self.element], 0.0, 0.0])

    def evaluate(self, mbs, t: float) -> ContactRecord:
        """The contact from the current state, at this step's material point of the wire."""
        tube, velocity = self.frame.place(self.surface, mbs, t)
        seg, v0, v1 = self.wire.segment(mbs, self.element)
        r = seg.at(self.xi)[0]
        a, b = tube.segments()[self.segment]
        s = point_on_segment(r, a, b)
        c = a + s * (b - a)
        d = float(np.linalg.norm(r - c))
        where = Closest(self.xi, r, c, d, (r - c) / d if d > 0 else np.array([0.0, 1.0, 0.0]), self.segment, s)
        f = tube_force(tube, self.wire.radius, where, self.wire.point_velocity(self.element, self.xi, v0, v1),
                       velocity(c))
        self.now = ContactRecord(f.force, f.normal_force, f.gap, where)
        return self.now

    def _load(self, mbs, t, load):
        return list(self.evaluate(mbs, t).force)


class RigidWireContact:
    """A straight rigid wire along the track (the main wire) on one surface: it pushes the strip."""

    def __init__(self, height: float, lateral: float, radius: float, surface: Tube, frame: StripFrame, name: str):
        self.height, self.lateral, self.radius = height, lateral, radius
        self.surface, self.frame, self.name = surface, frame, name
        self.now = ContactRecord()

    def place(self, mbs, t: float) -> None:  # noqa: D102 - nothing moves on a rigid wire
        return None

    def evaluate(self, mbs, t: float) -> ContactRecord:
        """The wire is square to the head's plane x = x_s, where every surface lies: the closest
        pair is the wire's point in that plane and its projection on the nearest centreline."""
        tube, velocity = self.frame.place(self.surface, mbs, t)
        p = np.array([tube.points[0][0], self.height, self.lateral])
        best = None
        for k, (a, b) in enumerate(tube.segments()):
            s = point_on_segment(p, a, b)
            c = a + s * (b - a)
            d = float(np.linalg.norm(p - c))
            if best is None or d < best.distance:
                best = Closest(0.5, p, c, d, (p - c) / d if d > 0 else np.array([0.0, 1.0, 0.0]), k, s)
        f = tube_force(tube, self.radius, best, (0.0, 0.0, 0.0), velocity(best.centre))
        self.now = ContactRecord(f.force, f.normal_force, f.gap, best)
        return self.now


def add_strip_load(mbs, strip_marker: int, contacts: list) -> int:
    """The strip's share: minus the vertical forces on the wires of all its contacts (a rigid
    wire's evaluated here, a cable's reused from its load, evaluated before in the same residual)."""
    def load(mbs_, t, value):
        return -sum((c.evaluate(mbs_, t) if isinstance(c, RigidWireContact) else c.now).force[1] for c in contacts)
    return mbs.AddLoad(eii.LoadCoordinate(markerNumber=strip_marker, load=0.0, loadUserFunction=load,
                                          visualization={'show': False}))


def add_body_load(mbs, frame: BodyFrame, contacts: list) -> tuple[int, int]:
    """The body's share of its surfaces' contacts: minus the forces on the wires at the anchor, and
    the torque of their levers from it (the contacts' forces of this residual, evaluated before)."""
    def forces(mbs_, t):
        f, m = np.zeros(3), np.zeros(3)
        for c in contacts:
            if c.now.normal_force > 0.0:
                f -= c.now.force
                m -= np.cross(frame.lever(mbs_, t, c.now.where.centre), c.now.force)
        return f, m
    force = mbs.AddLoad(eii.LoadForceVector(markerNumber=frame.anchor.marker, loadVector=[0.0, 0.0, 0.0],
                                            loadVectorUserFunction=lambda m_, t, v: list(forces(m_, t)[0]),
                                            visualization={'show': False}))
    torque = mbs.AddLoad(eii.LoadTorqueVector(markerNumber=frame.anchor.marker, loadVector=[0.0, 0.0, 0.0],
                                              loadVectorUserFunction=lambda m_, t, v: list(forces(m_, t)[1]),
                                              visualization={'show': False}))
    return force, torque
