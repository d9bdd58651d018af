"""A wire on a horn tube and on a strip with rounded ends (contact/tube.py), against closed forms.

Quasi-static: a rigid straight wire, held along and across the track, is lowered onto a rigid horn
tube until the contact carries a vertical load V. The wire and the horn's axis cross at an angle, so
at the closest pair the normal is n = a x w / |a x w| (a: horn axis, w: wire direction): the
frictionless wedge gives N = V / n_y, the lateral force N n_z and the along-track force N n_x. With
the horn sliding along the track under the wire (the train moving), Coulomb's cone adds
-mu N t (t: unit sliding direction in the tangent plane): V = N (n_y - mu t_y).
"""
import math

import numpy as np
import pytest

from pantocat.config.three_d import TubeContactLaw
from pantocat.contact.tube import HermiteSegment, Tube, closest, strip_capsule, tube_force

HORN_LAW = TubeContactLaw(stiffness=5e5, damping=0.0, friction=0.3)
WIRE_RADIUS = 0.006  # m, a 120 mm^2 contact wire


def _horn(alpha_deg: float) -> Tube:
    """A right horn from the strip end (z = 0.55 m) falling outwards at alpha, 12 mm tube."""
    a = math.radians(alpha_deg)
    start = np.array([0.0, 0.0, 0.55])
    tip = start + 0.45 * np.array([0.0, -math.sin(a), math.cos(a)])
    return Tube("horn", (tuple(start), tuple(tip)), 0.012, HORN_LAW)


def _wire(direction: np.ndarray, through: np.ndarray, height: float) -> HermiteSegment:
    """A straight wire element through ``through`` lifted by ``height``, as a Hermite curve."""
    w = direction / np.linalg.norm(direction)
    centre = through + np.array([0.0, height, 0.0])
    return HermiteSegment(centre - w, w, centre + w, w, 2.0)


def _direction(horizontal_deg: float, vertical_deg: float) -> np.ndarray:
    h, v = math.radians(horizontal_deg), math.radians(vertical_deg)
    return np.array([math.cos(v) * math.cos(h), math.sin(v), math.cos(v) * math.sin(h)])


def _press(horn: Tube, w: np.ndarray, load: float, velocity=(0.0, 0.0, 0.0)):
    """The wire's height (bisection) at which the contact's vertical force is ``load``."""
    through = np.asarray(horn.points[0]) + 0.5 * (np.asarray(horn.points[1]) - np.asarray(horn.points[0]))
    lo, hi = 0.001, 0.05   # from deep in the tube (wire above its axis) to clear of it
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        f = tube_force(horn, WIRE_RADIUS, closest(_wire(w, through, mid), horn), velocity)
        lo, hi = (mid, hi) if f.force[1] > load else (lo, mid)
    return f


def _normal(horn: Tube, w: np.ndarray) -> np.ndarray:
    a = np.asarray(horn.points[1]) - np.asarray(horn.points[0])
    n = np.cross(a, w)
    n /= np.linalg.norm(n)
    return n if n[1] > 0 else -n


@pytest.mark.parametrize("alpha, horizontal, vertical", [(25.0, 0.0, 0.0), (25.0, 7.5, 2.0), (40.0, -12.0, 3.0)])
def test_frictionless_wedge(alpha, horizontal, vertical):
    horn, w, load = _horn(alpha), _direction(horizontal, vertical), 100.0
    f = _press(horn, w, load)
    n = _normal(horn, w)
    normal = load / n[1]
    assert f.normal_force == pytest.approx(normal, rel=0.02)
    assert f.force[2] == pytest.approx(normal * n[2], rel=0.02)          # pushed sideways, outwards
    assert f.force[2] > 0.2 * load
    if horizontal:
        assert f.force[0] == pytest.approx(normal * n[0], rel=0.02)
    assert -f.gap == pytest.approx(normal / HORN_LAW.stiffness, rel=0.02)  # 0.2 mm into a 12 mm tube


@pytest.mark.parametrize("alpha, horizontal", [(25.0, 0.0), (30.0, 7.5)])
def test_coulomb_cone_with_the_horn_sliding_along_the_track(alpha, horizontal):
    horn, w, load = _horn(alpha), _direction(horizontal, 2.0), 100.0
    v_rel = np.array([-0.05, 0.0, 0.0])        # the bow runs on at 0.05 m/s under the wire
    f = _press(horn, w, load, velocity=v_rel)
    n = _normal(horn, w)
    vt = v_rel - (v_rel @ n) * n
    t = vt / np.linalg.norm(vt)
    normal = load / (n[1] - HORN_LAW.friction * t[1])
    expected = normal * (n - HORN_LAW.friction * t)
    assert f.normal_force == pytest.approx(normal, rel=0.02)
    assert np.linalg.norm(f.tangential) == pytest.approx(HORN_LAW.friction * f.normal_force, rel=0.02)
    for k in (0, 2):
        assert f.force[k] == pytest.approx(expected[k], rel=0.02)
    assert f.force[0] > 0.0                      # friction drags the wire along with the bow (+x)


def test_closest_point_of_a_sagging_wire_against_dense_sampling():
    horn = _horn(30.0)
    r0, r1 = np.array([-1.0, 0.05, 0.7]), np.array([1.0, 0.02, 0.78])
    wire = HermiteSegment(r0, np.array([1.0, -0.12, 0.05]), r1, np.array([1.0, 0.09, 0.03]), 2.0)
    c = closest(wire, horn)
    a, b = (np.asarray(p) for p in horn.points)
    xs = np.linspace(0.0, 1.0, 20001)
    best = min(float(np.min(np.linalg.norm(wire.at(x)[0] - (a + np.linspace(0, 1, 2001)[:, None] * (b - a)),
                                           axis=1))) for x in xs[::20])
    assert c.distance == pytest.approx(best, abs=2e-5)
    assert 0.0 < c.xi < 1.0


def test_strip_with_rounded_ends_is_flat_on_top_and_round_at_its_end():
    law = TubeContactLaw(stiffness=5e4)
    strip = strip_capsule("strip", (0.0, 0.0, 0.0), 0.55, 0.02, law)
    across = HermiteSegment(np.array([-1.0, 0.005, 0.2]), np.array([1.0, 0, 0]),
                            np.array([1.0, 0.005, 0.2]), np.array([1.0, 0, 0]), 2.0)
    mid = closest(across, strip)
    assert mid.normal == pytest.approx([0.0, 1.0, 0.0], abs=1e-9)
    assert mid.distance - 0.02 == pytest.approx(0.005, abs=1e-9)
    beyond = HermiteSegment(np.array([-1.0, -0.01, 0.57]), np.array([1.0, 0, 0]),
                            np.array([1.0, -0.01, 0.57]), np.array([1.0, 0, 0]), 2.0)
    end = closest(beyond, strip)
    assert end.normal[2] > 0.5 and end.normal[1] > 0.0   # round the end: pushed out and up
    f = tube_force(strip, WIRE_RADIUS, end, (0.0, 0.0, 0.0))
    assert f.gap < 0 and f.force[2] > 0
    clear = HermiteSegment(np.array([-1.0, 0.05, 0.2]), np.array([1.0, 0, 0]),
                           np.array([1.0, 0.05, 0.2]), np.array([1.0, 0, 0]), 2.0)
    assert tube_force(strip, WIRE_RADIUS, closest(clear, strip), (0.0, -1.0, 0.0)).normal_force == 0.0
