"""What every dynamic solver starts from: the static equilibrium of the catenary with the
pantographs pressing at their start positions, and the strip heights that match it."""
from __future__ import annotations

import time as _time
from dataclasses import dataclass

import numpy as np

from ..catenary.linearised import WireTangent, wire_tangent
from ..catenary.static_cache import cached_static_equilibrium
from ..catenary.statics import StaticSolution
from ..config.simulation import SimulationConfig
from ..contact.moving_contact import static_penetration
from ..pantograph import mean_contact_force


@dataclass
class StaticStart:
    static: StaticSolution
    state: dict[int, np.ndarray]        # ODE2 coordinates per catenary node of the static model
    head_heights: list[float]           # m, strip height of each pantograph (config order)
    static_support_dy: np.ndarray       # m, unloaded CW height at the supports (uplift reference)
    wall_time: float                    # s


def static_start(cfg: SimulationConfig, static: StaticSolution | None = None) -> StaticStart:
    """Static equilibrium (of the line in the run's dimensions, from the cache), then the catenary
    under each pantograph's mean force at its start (vertical point loads, in 2D and 3D alike)."""
    t0 = _time.perf_counter()
    n_strips = sum(len(p.model.strips) for p in cfg.pantographs)
    if static is not None and static.dimensions != cfg.dimensions:
        raise ValueError(f"a {static.dimensions}D static state given for a {cfg.dimensions}D run of '{cfg.file}'")
    if static is None:
        static = cached_static_equilibrium(cfg.meshed_catenary(), cfg.solver.element_length, n_probes=max(n_strips, 1),
                                           dimensions=cfg.dimensions)
    wall = _time.perf_counter() - t0
    unloaded_cw = static.wire_dy("contact_wire")

    loads = []
    for p in cfg.pantographs:
        f = mean_contact_force(p.model, cfg.speed) / len(p.model.strips)
        loads += [(p.start + s.x_offset, f) for s in p.model.strips]
    with static.point_loads(loads, "catenary under the pantographs' static force"):
        state = static.node_state()
        wire_y = [static.contact_wire_height(x) for x, _ in loads]

    heads, k = [], 0
    for p in cfg.pantographs:
        f_strip = mean_contact_force(p.model, cfg.speed) / len(p.model.strips)
        # strips of one pantograph sit at the mean wire height under them
        ys = wire_y[k:k + len(p.model.strips)]
        heads.append(float(np.mean(ys)) + static_penetration(cfg.contact, f_strip))
        k += len(p.model.strips)
    return StaticStart(static, state, heads, unloaded_cw[static.geometry.support_nodes], wall)


def static_tangents(static: StaticSolution, state: dict[int, np.ndarray]) -> dict[str, WireTangent]:
    """The tensioned-beam model of every wire about the static state ``state`` (node coordinates)."""
    out = {}
    for wire in (static.handles.contact_wire, static.handles.messenger_wire):
        if wire is not None:
            q = np.concatenate([state[n] for n in wire.nodes])
            out[wire.name] = wire_tangent(static.mbs, wire.nodes, wire.elements, q, wire.cable)
    return out
