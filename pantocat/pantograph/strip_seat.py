"""One contact strip on its seat on the bow: the strip slides along the bow's vertical (the bow's
local y) and rides on its head suspension (spring box or pneumatic cylinder,
:mod:`~pantocat.pantograph.head_suspension`), directly or through a bushing:

    no ``bushing`` in the file:   bow --[head suspension]-- strip
    with one:                     bow --[head suspension]-- carrier --[bushing k_b, c_b]-- strip

The carrier (spring-box plunger and strip seat, mass m_c) slides on the bow as the strip does; the
bushing is a linear spring-damper along the slide (``ObjectConnectorSpringDamper`` between the two
bodies' reference points, which both stay on the slide's line). Statics, F_c the strip's share of
the contact force, m its mass: the bushing carries F_b = F_c + m g (its preload), the suspension
F_b + m_c g. With the bow held the strip sees the two in series, 1/k = 1/k_s + 1/k_b, and carrier
and strip vibrate at the two roots of det(K - w^2 M) = 0, K = [[k_s + k_b, -k_b], [-k_b, k_b]],
M = diag(m_c, m) (tests/pantograph/test_strip_bushing.py checks both).
"""
from __future__ import annotations

from dataclasses import dataclass
from types import ModuleType
from typing import Callable

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from ..config.multibody import StripBody
from .head_suspension import HeadItems, Relative, add_head_suspension
from .linkage import GRAVITY

# kg m^2, numerical: the slide holds the carrier's rotation, so its inertia carries no dynamics
CARRIER_INERTIA = 1e-5
# where the carrier's reference point sits, as a fraction of the seat-to-strip distance: drawing only
# (the bushing's force law does not depend on its length), kept off both ends so neither connector
# has a zero length, along which a distance spring has no direction
CARRIER_AT = 0.5
_HIDDEN = {'show': False, 'drawSize': -1.0, 'color': [-1.0] * 4}


@dataclass
class StripSeat:
    """Where a strip sits on the bow, absolute, in the static layout."""

    base: np.ndarray                  # m, the bow's point under the strip (the suspension's support)
    axis: np.ndarray                  # unit vector of the slide: the bow's y
    along: float                      # m, from ``base`` to the strip's reference point along ``axis``
    rotation: float                   # rad, the bow's planar angle
    marker: Callable[[bool], int]     # (with orientation?) -> a marker on the bow at ``base``
    marker_turn: float = 0.0          # rad, the bow markers' frames from the bow's frame (flexible bow)


@dataclass
class StripItems:
    """What :func:`add_strip` created for one strip."""

    node: int                         # the strip's node: coordinate ``Y`` of its bodies module is vertical
    nodes: list[int]                  # every node created, in order (initial coordinates follow it)
    marker: int                       # MarkerNodeCoordinate on the strip's vertical coordinate
    head: HeadItems
    bushing: int | None = None        # ObjectConnectorSpringDamper, carrier -> strip
    bushing_stroke: Callable[[exu.MainSystem], float] | None = None   # m, strip on the carrier from static, up +


def _relative(con: dict, reference: float) -> Relative:
    """Change of a distance connector's length from ``reference`` (m) and its rate, from its output."""
    def relative(mbs: exu.MainSystem) -> tuple[float, float]:
        d = np.asarray(mbs.GetObjectOutput(con["i"], exu.OutputVariableType.Displacement))
        v = np.asarray(mbs.GetObjectOutput(con["i"], exu.OutputVariableType.Velocity))
        dist = float(np.linalg.norm(d))
        return dist - reference, float(d @ v) / dist
    return relative


def _slider(mbs: exu.MainSystem, kind: ModuleType, seat: StripSeat, along: float, init: Callable[[int], np.ndarray],
            mass: float, inertia: float, length: float | None = None, graphics: list | None = None) -> tuple[int, int]:
    return kind.sliding_strip(mbs, seat.base + along * seat.axis, seat.rotation, init(kind.COORDINATES), mass, inertia,
                              lambda: seat.marker(True), length=length, graphics=graphics, seat_angle=seat.marker_turn)


def _suspension(mbs: exu.MainSystem, kind: ModuleType, s: StripBody, seat: StripSeat, obj: int, along: float,
                preload: float, keep: list, quasi_static: bool) -> HeadItems:
    """The head suspension from the seat to body ``obj`` (the strip, or its carrier) at ``along``."""
    con: dict = {}
    head = add_head_suspension(mbs, s.suspension, (seat.marker(False), kind.centre_marker(mbs, obj)),
                               relative=_relative(con, float(along)), static_force=preload, keep=keep, kind="spring",
                               reference_length=float(along), quasi_static=quasi_static)
    con["i"] = head.connector
    return head


def add_strip(mbs: exu.MainSystem, kind: ModuleType, s: StripBody, seat: StripSeat, init: Callable[[int], np.ndarray],
              contact_share: float, keep: list, quasi_static: bool = False) -> StripItems:
    """Add strip ``s`` on ``seat``: its body (and carrier and bushing when ``s.bushing`` is set) and its
    head suspension, preloaded for ``contact_share`` (N, this strip's static contact force) plus the
    weights it carries. ``kind``: bodies2d or bodies3d; ``init(n)``: each new node's initial coordinates
    in creation order; ``quasi_static``: pneumatic chambers at the supply pressure (a static solve)."""
    # a preload other than the share: the static solve moves the bow by (share - preload) / k
    preload = getattr(s.suspension, "preload", None)
    spring = contact_share if preload is None else preload
    if s.bushing is None:
        node, obj = _slider(mbs, kind, seat, seat.along, init, s.mass, s.inertia, s.length)
        head = _suspension(mbs, kind, s, seat, obj, seat.along, spring + s.mass * GRAVITY, keep, quasi_static)
        return StripItems(node, [node], kind.coordinate_marker(mbs, node, kind.Y), head)
    b = s.bushing
    c_along = CARRIER_AT * seat.along
    plunger = [exu.graphics.Brick(centerPoint=[0.0, 0.0, 0.0], size=[0.04, 0.02, 0.04], color=exu.graphics.color.steelblue)]
    carrier_node, carrier = _slider(mbs, kind, seat, c_along, init, b.carrier_mass, CARRIER_INERTIA, graphics=plunger)
    node, obj = _slider(mbs, kind, seat, seat.along, init, s.mass, s.inertia, s.length)
    bushing_load = contact_share + s.mass * GRAVITY
    head = _suspension(mbs, kind, s, seat, carrier, c_along, spring + s.mass * GRAVITY + b.carrier_mass * GRAVITY, keep,
                       quasi_static)
    reference = float(seat.along - c_along)
    # Exudyn's ``force`` is a tension: the preloaded bushing pushes the strip up by F_b
    bushing = mbs.AddObject(eii.ObjectConnectorSpringDamper(
        markerNumbers=[kind.centre_marker(mbs, carrier), kind.centre_marker(mbs, obj)], referenceLength=reference,
        stiffness=b.stiffness, damping=b.damping, force=-bushing_load, visualization=_HIDDEN))
    stroke = _relative({"i": bushing}, reference)
    return StripItems(node, [carrier_node, node], kind.coordinate_marker(mbs, node, kind.Y), head, bushing,
                      lambda mbs_: stroke(mbs_)[0])
