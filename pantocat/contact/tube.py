"""Contact of a wire with a tube, in 3D: a horn (a tube of radius r_h around its centreline
polyline) or a strip with rounded ends (a capsule: the tube around the strip's centreline segment,
closed by half-spheres), in the model's frame (x along the track, y up, z lateral). Pure geometry and law, no Exudyn: the caller reads the wire and the head
and applies the forces.

The wire is its cubic Hermite curve on one element, r(xi) = sum N_i(xi) q_i (positions and slopes
dr/ds of its two nodes, element length L). Its closest point to a centreline segment [a, b] is
found by Newton on xi, started from the closest pair of the element's chord and the segment: at the
pair (r, c) the separation d = |r - c| and the normal n = (r - c)/d follow the tube's surface (a
wire on a horn's flank is pushed up and sideways; at a capsule's end, round it). Gap
g = d - r_w - r_t (< 0: interpenetration delta = -g). Normal force F_n = k delta^e + c d(delta)/dt
>= 0 (``laws.penalty_contact``); Coulomb friction F_t = -mu F_n v_t / sqrt(|v_t|^2 + v_s^2) against
the relative sliding velocity v_t of the wire over the tube in the tangent plane (v_s: a
regularising slip velocity, so the law is smooth at sticking; for |v_t| >> v_s it is the cone
|F_t| = mu F_n). The force on the wire is F_n n + F_t; the tube takes its opposite.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import Sequence

import numpy as np

from ..catenary.cable2d import hermite
from ..laws import penalty_contact

Vec = np.ndarray


@dataclass(frozen=True)
class Tube:
    """A contact surface: the tube of ``radius`` (m) around the polyline ``points`` (m, 3D, in the
    frame the caller gives), with its penalty law (``stiffness`` N/m^e, ``exponent``, ``damping``
    N s/m, ``friction`` mu, ``slip_velocity`` m/s: any record with these fields). One segment:
    a strip with rounded ends; several: a horn."""

    name: str
    points: tuple[tuple[float, float, float], ...]
    radius: float
    law: object

    def segments(self) -> list[tuple[Vec, Vec]]:
        p = [np.asarray(x, float) for x in self.points]
        return list(zip(p[:-1], p[1:]))


@dataclass(frozen=True)
class HermiteSegment:
    """One wire element: node positions r0, r1 and slopes t0, t1 (dr/ds) over its length (m)."""

    r0: Vec
    t0: Vec
    r1: Vec
    t1: Vec
    length: float

    @cached_property
    def _q(self) -> Vec:
        return np.array((self.r0, self.t0, self.r1, self.t1), float)

    def at(self, xi: float) -> tuple[Vec, Vec, Vec]:
        """Position, dr/dxi and d2r/dxi2 at xi in [0, 1]."""
        s, ds, dds = hermite(xi, self.length)
        q = self._q
        return np.dot(s, q), np.dot(ds, q), np.dot(dds, q)


@dataclass(frozen=True)
class Closest:
    """The closest pair of a wire element and a tube: wire parameter xi, wire point, centreline
    point, separation d (m), unit normal from the tube to the wire, segment index and parameter."""

    xi: float
    wire: Vec
    centre: Vec
    distance: float
    normal: Vec
    segment: int
    t: float


def _clamp(x: float) -> float:
    return 0.0 if x < 0.0 else 1.0 if x > 1.0 else x


def point_on_segment(p: Vec, a: Vec, b: Vec) -> float:
    """Parameter t in [0, 1] of the point of [a, b] closest to p."""
    ab = b - a
    den = float(ab @ ab)
    return _clamp(float((p - a) @ ab) / den) if den > 0.0 else 0.0


def segment_segment(p0: Vec, p1: Vec, a: Vec, b: Vec) -> tuple[float, float]:
    """Parameters (s, t) in [0, 1] of the closest pair of segments [p0, p1] and [a, b]
    (Ericson, Real-Time Collision Detection, 5.1.9)."""
    d1, d2, r = p1 - p0, b - a, p0 - a
    aa, ee, f = float(d1 @ d1), float(d2 @ d2), float(d2 @ r)
    c, bb = float(d1 @ r), float(d1 @ d2)
    den = aa * ee - bb * bb
    s = _clamp((bb * f - c * ee) / den) if den > 1e-14 * aa * ee else 0.0
    t = (bb * s + f) / ee
    if t < 0.0 or t > 1.0:
        t = _clamp(t)
        s = _clamp((t * bb - c) / aa)
    return s, t


def _newton_on_wire(wire: HermiteSegment, a: Vec, b: Vec, xi: float) -> tuple[float, float]:
    """Newton on xi for min |r(xi) - c(xi)|, c the closest point of [a, b] to r(xi)."""
    ab = b - a
    axis = ab / math.sqrt(float(ab @ ab))
    t = 0.0
    for _ in range(12):
        r, dr, ddr = wire.at(xi)
        t = point_on_segment(r, a, b)
        e = r - (a + t * ab)
        inner = 0.0 < t < 1.0
        drp = dr - (dr @ axis) * axis if inner else dr  # the part of dr the segment cannot follow
        g, h = float(e @ dr), float(drp @ drp + e @ ddr)
        step = -g / h if h > 0.0 else (-0.1 if g > 0 else 0.1)
        new = _clamp(xi + step)
        if abs(new - xi) < 1e-12:
            break
        xi = new
    return xi, t


def closest(wire: HermiteSegment, tube: Tube) -> Closest:
    """The closest pair of the wire element and the tube's centreline (all its segments)."""
    best = None
    for k, (a, b) in enumerate(tube.segments()):
        s0, _ = segment_segment(wire.r0, wire.r1, a, b)
        xi, t = _newton_on_wire(wire, a, b, s0)
        r = wire.at(xi)[0]
        c = a + t * (b - a)
        d = float(np.linalg.norm(r - c))
        if best is None or d < best.distance:
            n = (r - c) / d if d > 0.0 else np.array([0.0, 1.0, 0.0])
            best = Closest(xi, r, c, d, n, k, t)
    return best


@dataclass(frozen=True)
class TubeForce:
    """The contact of a wire with a tube: force on the wire (N, 3D; the tube takes its opposite),
    its normal and tangential parts, the gap (m, < 0: interpenetration) and where."""

    force: Vec
    normal_force: float
    tangential: Vec
    gap: float
    where: Closest


def tube_force(tube: Tube, wire_radius: float, where: Closest, wire_velocity: Sequence[float],
               tube_velocity: Sequence[float] = (0.0, 0.0, 0.0)) -> TubeForce:
    """Penalty normal force and regularised Coulomb friction at the closest pair ``where``, from the
    velocities (m/s) of the wire point and of the tube's surface point there."""
    law = tube.law
    n = where.normal
    gap = where.distance - wire_radius - tube.radius
    v = np.asarray(wire_velocity, float) - np.asarray(tube_velocity, float)
    vn = float(v @ n)
    fn, _ = penalty_contact(law.stiffness, law.exponent, law.damping, -gap, -vn)
    if fn <= 0.0:
        zero = np.zeros(3)
        return TubeForce(zero, 0.0, zero, gap, where)
    vt = v - vn * n
    ft = -law.friction * fn * vt / math.sqrt(float(vt @ vt) + law.slip_velocity ** 2)
    return TubeForce(fn * n + ft, fn, ft, gap, where)


def strip_capsule(name: str, centre: Sequence[float], half_length: float, end_radius: float,
                  law: object) -> Tube:
    """A strip with rounded ends as a tube: the capsule of ``end_radius`` around the strip's
    centreline from -``half_length`` to +``half_length`` across the track, its top at ``centre``
    (the model's frame: x along, y up, z lateral): the centreline lies ``end_radius`` below the top."""
    x, y, z = (float(c) for c in centre)
    yc = y - end_radius
    return Tube(name, ((x, yc, z - half_length), (x, yc, z + half_length)), end_radius, law)
