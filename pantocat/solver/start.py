"""What every dynamic solver starts from: the static equilibrium of the catenary with the
pantographs pressing at their start positions, and the strip heights that match it."""
from __future__ import annotations

import time as _time
from dataclasses import dataclass

import numpy as np

from ..catenary.linearised import WireTangent, wire_tangent
from ..catenary.statics import StaticSolution, find_static_equilibrium
from ..config.simulation import SimulationConfig
from ..contact.moving_contact import static_penetration
from ..errors import SolverError


@dataclass
class StaticStart:
    static: StaticSolution
    state: dict[int, np.ndarray]        # ODE2 coordinates per catenary node of the static model
    head_heights: list[float]           # m, strip height of each pantograph (config order)
    static_support_dy: np.ndarray       # m, unloaded CW height at the supports (uplift reference)
    wall_time: float                    # s


def static_start(cfg: SimulationConfig, static: StaticSolution | None = None) -> StaticStart:
    """Static equilibrium, then the catenary under each pantograph's mean force at its start."""
    t0 = _time.perf_counter()
    n_strips = sum(len(p.model.strips) for p in cfg.pantographs)
    if static is None:
        static = find_static_equilibrium(cfg.catenary, cfg.solver.element_length, n_probes=max(n_strips, 1))
    wall = _time.perf_counter() - t0
    unloaded_cw = static.wire_dy("contact_wire")

    loads = []
    for p in cfg.pantographs:
        f = p.model.mean_contact_force(cfg.speed) / len(p.model.strips)
        loads += [(p.start + s.x_offset, f) for s in p.model.strips]
    with static.point_loads(loads, "catenary under the pantographs' static force"):
        state = static.node_state()
        wire_y = [static._cw_y(*static.handles.contact_wire.element_at(x)) for x, _ in loads]

    heads, k = [], 0
    for p in cfg.pantographs:
        f_strip = p.model.mean_contact_force(cfg.speed) / len(p.model.strips)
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
            out[wire.name] = wire_tangent(static.mbs, wire.nodes, wire.elements, q)
    return out


def divergence_error(cfg: SimulationConfig, t_fail: float, why: str) -> SolverError:
    """A divergence reported the same way by every solver: when, where, what to try."""
    lead = max(cfg.pantographs, key=lambda p: p.start)
    h = cfg.solver.time_step
    x = lead.start + cfg.speed * t_fail
    span = 1 + int(np.searchsorted(cfg.catenary.support_x, x, side="right")) - 1
    hint = ""
    if cfg.solver.mode == "cosim":
        hint = (f" In co-simulation also try a smaller solver.mb_tolerance (now {cfg.solver.mb_tolerance:g}) "
                "or solver.mb_max_step.")
    return SolverError(
        f"the dynamic solver diverged at t = {t_fail:.4f} s, pantograph '{lead.name}' at x = {x:.1f} m "
        f"(span {span}) [{why}]. Try a smaller solver.time_step (now {h * 1e3:g} ms), more numerical "
        f"damping (solver.spectral_radius lower than {cfg.solver.spectral_radius:g}), or a softer "
        "contact stiffness." + hint)


def write_solution_to(ss, solution_file, write_period: float):
    """Let Exudyn write the viewer's solution file to ``solution_file + '.part'`` (binary, every
    ``write_period`` s); the caller renames it once the run has finished. Returns that path."""
    from pathlib import Path

    if solution_file is None:
        return None
    tmp = Path(str(solution_file) + ".part")
    ss.solution.file.write = True
    ss.solution.file.binary = True
    ss.solution.file.name = str(tmp)
    ss.solution.file.writePeriod = write_period
    ss.solution.file.writeInitialValues = True
    return tmp
