"""Lumped-mass pantograph: a vertical chain of masses, springs, dampers and bump stops."""
from __future__ import annotations

from dataclasses import dataclass

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np
from exudyn.utilities import CreateSymbolicUserFunction

from ..config.pantograph import LumpedPantograph
from .base import PantographHandles, StripHandles
from .head_suspension import add_head_suspension

esym = exu.symbolic
_HIDDEN = {'show': False, 'drawSize': -1.0, 'color': [-1.0] * 4}


def _stop_law(up: float, down: float, k_stop: float):
    """Link spring with bump stops: extra stiffness once the stroke leaves [-down, up]."""

    def law(mbs, t, itemNumber, displacement, velocity, stiffness, damping, offset):
        u = displacement - offset
        f = stiffness * u + damping * velocity
        f = f + esym.IfThenElse(u > esym.Real(up), esym.Real(k_stop) * (u - esym.Real(up)), esym.Real(0))
        f = f + esym.IfThenElse(u < esym.Real(-down), esym.Real(k_stop) * (u + esym.Real(down)), esym.Real(0))
        return f

    return law


@dataclass(frozen=True)
class Link:
    """The spring-damper under mass ``upper`` (head = 0), to mass ``lower`` (-1: the car roof)."""

    upper: int
    lower: int
    stiffness: float                 # N/m
    damping: float                   # N s/m
    stop_up: float | None = None     # m, free stroke upwards before the bump stop
    stop_down: float | None = None   # m, free stroke downwards
    stop_stiffness: float = 0.0      # N/m


def chain_links(model: LumpedPantograph) -> list[Link]:
    """The chain's links, head first: what the Exudyn builder, the fast solver and the FRF assemble."""
    n = len(model.masses)
    first = 1 if model.head_suspension is not None else 0  # the bow hangs on the head suspensions instead
    return [Link(i, i + 1 if i + 1 < n else -1, m.stiffness, m.damping, m.stop_up, m.stop_down, m.stop_stiffness)
            for i, m in enumerate(model.masses) if i >= first]


def chain_matrices(model: LumpedPantograph) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mass, damping and stiffness matrices of the chain (head first, the last link to the roof)."""
    n = len(model.masses)
    m = np.diag([x.mass for x in model.masses])
    k = np.zeros((n, n))
    c = np.zeros((n, n))
    for link in chain_links(model):
        i, j = link.upper, link.lower
        for mat, val in ((k, link.stiffness), (c, link.damping)):
            mat[i, i] += val
            if j >= 0:
                mat[j, j] += val
                mat[i, j] -= val
                mat[j, i] -= val
    return m, c, k


def mean_contact_force(model: LumpedPantograph, speed: float) -> float:
    """Force balance: the mean contact force (N) at a train speed (m/s)."""
    return model.static_uplift + model.aerodynamic_force(speed)


def static_deflections(model: LumpedPantograph, contact_force: float, speed: float) -> np.ndarray:
    """Displacement (m) of each mass, head first, from the unstressed chain when the head carries
    ``contact_force``. Gravity is not applied: the static uplift of a lumped model is the net
    force at the head, the mechanism balancing the weight (as the reference models define it)."""
    n = len(model.masses)
    ext = np.zeros(n)
    for i, m in enumerate(model.masses):
        # link i carries what acts on the masses above it: contact, aerodynamic force, and the
        # uplift once the lowest mass is included
        f = -contact_force + model.aerodynamic_force(speed) + (model.static_uplift if i == n - 1 else 0.0)
        ext[i] = f / m.stiffness if m.stiffness > 0 else 0.0
    if model.head_suspension is not None:
        ext[0] = 0.0  # the head suspensions are built in their static state (preload / working position)
    return np.cumsum(ext[::-1])[::-1]  # mass i moves by the stretch of every link below it


def build_lumped(mbs: exu.MainSystem, model: LumpedPantograph, *, name: str, x0: float, speed: float,
                 head_height: float, keep: list, rail_level: float = 0.0, dimensions: int = 2) -> PantographHandles:
    """Add the chain to ``mbs`` in static equilibrium under the mean contact force, the head at
    ``head_height`` (m). Masses move on vertical 1D coordinates, in 2D and 3D alike (``dimensions``
    does not matter); a chain has no working height, so ``rail_level`` does not matter."""
    mean = mean_contact_force(model, speed)
    dy = static_deflections(model, mean, speed)
    ground = mbs.AddNode(eii.NodePointGround(visualization={'show': False, 'drawSize': -1.0, 'color': [-1.0] * 4}))
    gmarker = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=ground, coordinate=0))
    to_vertical = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]  # the 1D coordinate runs along global y
    nodes, markers = [], []
    with_heads = model.head_suspension is not None
    for i, m in enumerate(model.masses):
        if i == 0 and with_heads:
            nodes.append(-1), markers.append(-1)  # the bow: one node per strip, below
            continue
        y_ref = head_height - dy[0] - 0.3 * i  # 0.3 m apart: drawing only
        node = mbs.AddNode(eii.NodeGenericODE2(referenceCoordinates=[0.0], initialCoordinates=[float(dy[i])],
                                               initialCoordinates_t=[0.0], numberOfODE2Coordinates=1))
        mbs.AddObject(eii.ObjectMass1D(nodeNumber=node, mass=m.mass, referencePosition=[x0, y_ref, 0.0],
                                       referenceRotation=to_vertical, visualization={'show': False, 'graphicsData': []}))
        nodes.append(node)
        markers.append(mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=node, coordinate=0)))
    for link in chain_links(model):
        below = markers[link.lower] if link.lower >= 0 else gmarker
        law = 0
        if link.stop_up is not None:
            law = CreateSymbolicUserFunction(mbs, _stop_law(link.stop_up, link.stop_down, link.stop_stiffness),
                                             'springForceUserFunction',
                                             itemTypeName='ObjectConnectorCoordinateSpringDamper')
            keep.append(law)
        # force k (q_i - q_below): links are unstressed at zero coordinates
        mbs.AddObject(eii.ObjectConnectorCoordinateSpringDamper(
            markerNumbers=[below, markers[link.upper]], stiffness=link.stiffness, damping=link.damping,
            springForceUserFunction=law, visualization=_HIDDEN))
    mbs.AddLoad(eii.LoadCoordinate(markerNumber=markers[-1], load=model.static_uplift))
    aero = model.aerodynamic_force(speed)
    if with_heads:
        return _with_head_suspensions(mbs, model, name, x0, mean, aero, head_height, dy, nodes, markers, keep)
    if aero:
        mbs.AddLoad(eii.LoadCoordinate(markerNumber=markers[0], load=aero))
    strips = [StripHandles(s.name, s.x_offset, nodes[0], 0, markers[0], head_height - dy[0]) for s in model.strips]
    return PantographHandles(name, x0, strips, mean, nodes)


def _with_head_suspensions(mbs, model: LumpedPantograph, name, x0, mean, aero, head_height, dy, nodes, markers,
                           keep) -> PantographHandles:
    """The bow split equally between the strips, each strip a mass on its own head suspension to
    the frame (second mass); the aerodynamic force shared by the strips."""
    n = len(model.strips)
    to_vertical = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
    frame_node, frame_marker = nodes[1], markers[1]
    strips, signals, heads, all_nodes = [], {}, [], list(nodes[1:])
    for s in model.strips:
        node = mbs.AddNode(eii.NodeGenericODE2(referenceCoordinates=[0.0], initialCoordinates=[float(dy[1])],
                                               initialCoordinates_t=[0.0], numberOfODE2Coordinates=1))
        mbs.AddObject(eii.ObjectMass1D(nodeNumber=node, mass=model.masses[0].mass / n,
                                       referencePosition=[x0 + s.x_offset, head_height - dy[1], 0.0],
                                       referenceRotation=to_vertical, visualization={'show': False, 'graphicsData': []}))
        marker = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=node, coordinate=0))

        def relative(mbs_, a=frame_node, b=node):
            q = mbs_.GetNodeOutput(b, exu.OutputVariableType.Coordinates) - \
                mbs_.GetNodeOutput(a, exu.OutputVariableType.Coordinates)
            v = mbs_.GetNodeOutput(b, exu.OutputVariableType.Coordinates_t) - \
                mbs_.GetNodeOutput(a, exu.OutputVariableType.Coordinates_t)
            return float(q), float(v)

        head = add_head_suspension(mbs, model.head_suspension, (frame_marker, marker), relative=relative,
                                   static_force=mean / n - aero / n, keep=keep)
        if aero:
            mbs.AddLoad(eii.LoadCoordinate(markerNumber=marker, load=aero / n))
        heads.append(head)
        signals[f"{s.name}_head_stroke_m"] = head.stroke
        signals[f"{s.name}_head_force_N"] = head.force
        all_nodes.append(node)
        strips.append(StripHandles(s.name, s.x_offset, node, 0, marker, head_height - dy[1]))
    return PantographHandles(name, x0, strips, mean, all_nodes, signals=signals, head_suspensions=heads)
