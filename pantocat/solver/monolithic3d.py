"""Monolithic solver in 3D (``dimensions: 3``): the 3D catenary (:mod:`pantocat.catenary.builder3d`),
pantographs with heads of real width (:mod:`pantocat.pantograph.head3d`; lumped chains, or the
multibody linkage of 3D bodies, :mod:`pantocat.pantograph.bodies3d`) and the 3D moving
contact (:mod:`pantocat.contact.contact3d`) in one Exudyn system; the time integration, its
settings and the static start are the planar solver's (:mod:`pantocat.solver.monolithic`)."""
from __future__ import annotations

import time as _time
from dataclasses import dataclass, field

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from ..catenary.builder3d import build_catenary_3d
from ..catenary.statics3d import StaticSolution3D, find_static_equilibrium_3d
from ..config.simulation import SimulationConfig
from ..contact.contact3d import MovingContact3D
from ..pantograph import PantographHandles, StripHandles, build_pantograph, kind_of
from ..pantograph.head3d import HeadProfile, head_graphics
from .monolithic import MonolithicSystem, run_system, set_initial_state
from .result import RunResult, StripSeries
from .scaffold import RunScaffold
from .start import static_start


@dataclass
class StripSeries3D(StripSeries):
    """A strip's record in 3D: also where on the strip the wire ran and what the head did there."""

    lateral: np.ndarray = None        # m, contact position on the strip from the centre line (+ right)
    zone: np.ndarray = None           # 0 strip, 1 horn, 2 off the bow (pantograph/head3d.py)
    lateral_force: np.ndarray = None  # N, lateral force on the wire (horns)
    head: HeadProfile = None


def _draw_head(mbs: exu.MainSystem, ph, profiles: list[HeadProfile]) -> None:
    """Show the strips and horns in Exudyn's viewer on the head's mass (a lumped head moves
    vertically only, so the viewer draws it at its start position, as in the planar model)."""
    head_node = ph.strips[0].node
    for i in reversed(range(mbs.systemData.NumberOfObjects())):  # the pantograph was added last
        o = mbs.GetObject(i)
        if o.get('objectType') == 'Mass1D' and int(o.get('nodeNumber', -1)) == int(head_node):
            mbs.SetObjectParameter(i, 'VgraphicsData', [g for s, pr in zip(ph.strips, profiles)
                                                        for g in head_graphics(pr, s.x_offset)])
            mbs.SetObjectParameter(i, 'Vshow', True)
            return


@dataclass
class Strip3D:
    """One strip of a 3D head on the line and what is recorded of it (the planar solver's run loop
    asks it to record and to give its series)."""

    pantograph: PantographHandles
    strip: StripHandles
    contact: MovingContact3D
    head: HeadProfile
    rows: list = field(default_factory=list)

    def record(self, mbs: exu.MainSystem) -> None:
        s = self.contact.state(mbs)
        self.rows.append((s["vertical"], s["strip_y"], s["u"], s["zone"], s["lateral"]))

    def series(self) -> StripSeries3D:
        rows = np.array(self.rows, dtype=float)
        return StripSeries3D(self.pantograph.name, self.strip.name, self.strip.x_offset, rows[:, 0], rows[:, 1],
                             lateral=rows[:, 2], zone=rows[:, 3].astype(int), lateral_force=rows[:, 4],
                             head=self.head)


def _add_pantographs(mbs: exu.MainSystem, cfg: SimulationConfig, static: StaticSolution3D, cat, start,
                     keep: list) -> tuple[list, list[Strip3D]]:
    pantos, strips = [], []
    z_cw = static.wire_z("contact_wire")
    for p, head in zip(cfg.pantographs, start.head_heights):
        profiles = [HeadProfile.of(s, p.model.horn_profile) for s in p.model.strips]
        # a crowned strip touches below its centre: raise the head by the profile where the wire runs
        u0 = [float(np.interp(p.start + s.x_offset, static.geometry.node_x, z_cw)) - p.lateral.at(0.0)
              for s in p.model.strips]
        head -= float(np.mean([pr.surface(u)[0] for pr, u in zip(profiles, u0)]))
        ph = build_pantograph(mbs, p.model, name=p.name, x0=p.start, speed=cfg.speed, head_height=head, keep=keep,
                              rail_level=-cfg.catenary.contact_wire_height, dimensions=3)
        pantos.append(ph)
        if not kind_of(p.model).draws_own_head:  # a multibody head draws its own 3D strips and horns
            _draw_head(mbs, ph, profiles)
        for sh, prof in zip(ph.strips, profiles):
            pos = (lambda x0: lambda t: x0 + cfg.speed * t)(p.start + sh.x_offset)
            mc = MovingContact3D(mbs, cfg.contact, cat.contact_wire, sh, prof, pos, p.lateral, f"{p.name}/{sh.name}")
            strips.append(Strip3D(ph, sh, mc, prof))
    return pantos, strips


def build_monolithic_3d(cfg: SimulationConfig, static: StaticSolution3D | None = None) -> MonolithicSystem:
    """Static equilibrium of the 3D line with the pantographs pressing, then the dynamic system."""
    t0 = _time.perf_counter()
    n_strips = sum(len(p.model.strips) for p in cfg.pantographs)
    if static is None:
        static = find_static_equilibrium_3d(cfg.catenary, cfg.solver.element_length, n_probes=max(n_strips, 1))
    start = static_start(cfg, static)  # vertical point loads on the 3D line: the planar start
    t_static = _time.perf_counter() - t0

    t1 = _time.perf_counter()
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    cat = build_catenary_3d(mbs, cfg.catenary, static.geometry, static.form, static.cw_profile, static.mw_profile,
                            n_probes=0)
    set_initial_state(mbs, cat, static, start.state)
    keep = list(cat.keep_alive)
    pantos, strips = _add_pantographs(mbs, cfg, static, cat, start, keep)
    sensors = [mbs.AddSensor(eii.SensorNode(nodeNumber=sa.node, storeInternal=True, writeToFile=False,
                                            outputVariableType=exu.OutputVariableType.Displacement))
               for sa in cat.steady_arms]
    return MonolithicSystem(SC, mbs, cat, pantos, strips, sensors, start.static_support_dy, keep, t_static,
                            _time.perf_counter() - t1, static)


def run(cfg: SimulationConfig, scaffold: RunScaffold, static: StaticSolution3D | None = None) -> RunResult:
    """Run one 3D simulation: the planar solver's stepping, records and failure reports."""
    return run_system(cfg, scaffold, build_monolithic_3d(cfg, static), info={"dimensions": 3})
