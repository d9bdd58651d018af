"""Any pantograph on the fast catenary (``solver: {mode: fast_cosim}``): the fast solver's
linearised catenary (``fast.model.LinearModel`` without pantograph chains, stepped by the compiled
kernel) as the FE side of the validated co-simulation scheme of ``solver/cosim.py``, the
pantographs in their own Exudyn system (any kind: lumped, multibody, ...) as the MB side, the two
met by the co-simulations' coupler (``solver/coupling.py``).

Per FE step t_n -> t_n+1 (Gauss-Seidel, FE first, the "strip" coupling of cosim.py):

1. each strip's motion over the step is predicted (cubic Hermite through its states at t_n-1 and
   t_n, extrapolated: ``coupling.extrapolate_motion``); the FE step evaluates the contact law in every
   Newton iteration against the wire's iterate and that predicted strip (its tangent in the
   low-rank Newton correction, as for the fast solver's own strips);
2. the interface element of each strip gets the wire's height, total and material velocity under
   the strip at t_n+1;
3. the MB side integrates [t_n, t_n+1] (DOPRI5, or generalized-alpha for a linkage:
   ``coupling.pantograph_solver``) with the contact force against the interface element;
4. the recorded force is the MB side's at t_n+1 (against the exact wire position there).

The pantograph physics is the Exudyn model's, unchanged; the catenary is the fast one (tensioned
beam, transverse coordinates only), so friction is not modelled (as for ``mode: fast``). A
pantograph with flexible bodies is built in 3D in its system (``pantograph.own_system_dimensions``);
it meets the planar line at its strips' centres.

In 3D (``dimensions: 3``) the FE side is the line linearised about its 3D statics
(``fast.model3d``), the pantographs are built of 3D bodies, and both sides evaluate the contact of
each strip's head surface (working length, crown, horns) with the wire where it runs across the
track, as the monolithic 3D run does: the FE step in the compiled kernel (``elements._on_head``,
the horn's lateral force on the wire's lateral field), the MB side against the interface element,
which then carries the wire's lateral position too (``contact.moving_contact.head_contact``).
"""
from __future__ import annotations

import bisect
import time as _time

import exudyn as exu
import numpy as np

from ..catenary.cable2d import hermite
from ..catenary.linear_line import LinearLine
from ..catenary.statics import StaticSolution
from ..config.simulation import SimulationConfig
from ..contact.moving_contact import FLAT
from ..pantograph import build_pantograph, own_system_dimensions
from .coupling import PantographSide, PantographStrip, extrapolate_motion
from .fast import records, step
from .fast.case import StripOnWire, failure, line_model, load_kernel, prepared_kernel
from .fast.catenary import cached_linear_line
from .result import RunResult
from .scaffold import RunScaffold


class _Sides:
    """The FE side (linear catenary, kernel records) and the MB side (Exudyn pantographs)."""

    def __init__(self, cfg: SimulationConfig, static: StaticSolution | LinearLine):
        self.cfg = cfg
        self.spatial = cfg.dimensions == 3
        self.model = model = line_model(cfg, static, chains=False)
        # in 3D each strip's head across the track and its pantograph's centre line, on both sides
        self.profiles = [model.heads(p) if self.spatial else [FLAT] * len(p.model.strips)
                         for p, _, _ in model.pantographs]
        strips = [StripOnWire(-1, 0.0, p.start + s.x_offset, prof if self.spatial else None,
                              p.lateral if self.spatial else None)
                  for (p, _, _), profs in zip(model.pantographs, self.profiles) for s, prof in zip(p.model.strips, profs)]
        self.integrator, self.k = prepared_kernel(cfg, model, strips)
        self.run_steps = load_kernel(self.k)  # the compiled code loaded here, not in the steps
        self.SC = exu.SystemContainer()
        self.mb = self.SC.AddSystem()
        self.keep: list = []
        self.pantographs, self.strips = [], []
        for (p, _, head), profs in zip(model.pantographs, self.profiles):
            ph = build_pantograph(self.mb, p.model, name=p.name, x0=p.start, speed=cfg.speed, head_height=head,
                                  keep=self.keep, rail_level=-cfg.catenary.contact_wire_height,
                                  dimensions=3 if self.spatial else own_system_dimensions(p.model))
            self.pantographs.append(ph)
            self.strips += [PantographStrip(self.mb, cfg.contact, ph, sh, p.start + sh.x_offset, cfg.speed,
                                            cfg.solver.interpolation, prof, p.lateral)
                            for sh, prof in zip(ph.strips, profs)]
        self.mb.Assemble()
        wire = self.k.wire
        # the wire as Python lists for the per-step lookups: per field (height; in 3D the lateral
        # position too) each element's coordinates and their reference values
        self._node_x, self._chord = wire.node_x.tolist(), wire.chord.tolist()
        fields = ((wire.dofs, wire.reference), (wire.zdofs, wire.zreference)) if self.spatial else \
            ((wire.dofs, wire.reference),)
        self._fields = [([tuple(r) for r in d.tolist()], [tuple(r) for r in ref.tolist()]) for d, ref in fields]

    def wire_under_strip(self, c: int, t: float) -> tuple[float, ...]:
        """(height m, total derivative d/dt y_w(x(t), t), material velocity m/s) under strip c; in 3D
        followed by the same three of the lateral position z_w (``InterfaceElement.advance``'s
        arguments). Scalar Python on lists (bisect, no numpy per call): called every step for every strip."""
        q, v = self.k.state.q, self.k.state.v
        x = self.strips[c].x(t)
        e = min(max(bisect.bisect_right(self._node_x, x) - 1, 0), len(self._chord) - 1)
        dx = self._node_x[e + 1] - self._node_x[e]
        n, dn, _ = hermite((x - self._node_x[e]) / dx, self._chord[e])
        out: tuple[float, ...] = ()
        for dofs, ref in self._fields:
            d0, d1, d2, d3 = dofs[e]
            r0, r1, r2, r3 = ref[e]
            w = (r0 + q[d0], r1 + q[d1], r2 + q[d2], r3 + q[d3])
            value = n[0] * w[0] + n[1] * w[1] + n[2] * w[2] + n[3] * w[3]
            slope = (dn[0] * w[0] + dn[1] * w[1] + dn[2] * w[2] + dn[3] * w[3]) / dx
            rate = n[0] * v[d0] + n[1] * v[d1] + n[2] * v[d2] + n[3] * v[d3]
            out += (float(value), float(rate + self.cfg.speed * slope), float(rate))
        return out


class _Coupler:
    """One coupled step at a time (module docstring), and what is recorded at the coupling times."""

    def __init__(self, sides: _Sides, scaffold: RunScaffold):
        self.s, self.scaffold, self.cfg = sides, scaffold, sides.cfg
        self.mb = PantographSide(sides.mb, sides.pantographs, sides.strips, self.cfg.solver, self.cfg.duration,
                                 [sides.wire_under_strip(c, 0.0) for c in range(len(sides.strips))])
        k = sides.k
        self.rec = records.records(1, len(sides.strips), len(k.uplift_dofs))
        self.uplift = [k.state.q[k.uplift_dofs].copy()]
        self.solves = 0
        self.mb.record(0.0)

    def step(self, n: int) -> str:
        """FE step n (t_n-1 -> t_n), then the MB window over it; returns why it failed, or ''."""
        s, h = self.s, self.cfg.solver.time_step
        t, k = n * h, s.k
        for c, st in enumerate(s.strips):
            k.strips.ext[c] = extrapolate_motion(st.strip_history, t)
        status, _, solves = s.run_steps(n, 1, k, self.rec)
        self.solves += solves
        if status != step.OK:
            return f"{failure(status)} on the catenary side"
        for c, st in enumerate(s.strips):
            st.interface.advance(t, *s.wire_under_strip(c, t))
        why = self.mb.window(t - h, t, list(self.rec.force[0]))
        if not why:
            self.uplift.append(k.state.q[k.uplift_dofs].copy())
        return why

    def info(self) -> dict:
        dims = {"dimensions": 3} if self.s.spatial else {}
        return {**self.mb.info(), "coupling": "strip", "coordinates": self.s.model.size,
                "bandwidth": self.s.integrator.lu.bandwidth, **dims}


def run(cfg: SimulationConfig, scaffold: RunScaffold, static: StaticSolution | None = None) -> RunResult:
    """Run one simulation: the fast catenary (planar, or linearised about the 3D statics) co-simulated
    with the Exudyn pantographs."""
    t0 = _time.perf_counter()
    line = cached_linear_line(cfg) if static is None else static
    t1 = _time.perf_counter()
    sides = _Sides(cfg, line)
    coupler = _Coupler(sides, scaffold)
    t2 = _time.perf_counter()
    h = cfg.solver.time_step
    steps = int(round(cfg.duration / h))
    for n in range(1, steps + 1):
        why = coupler.step(n)
        if why:
            coupler.mb.finish()
            raise scaffold.diverged(n * h, why)
        scaffold.report(n, n * h)
    t_dyn = _time.perf_counter() - t2
    coupler.mb.finish()
    model = sides.model
    up = np.array(coupler.uplift) + model.reference[model.uplift_dofs][None, :] - model.support_y_static[None, :]
    series = [st.series() for st in sides.strips]
    return scaffold.result(np.arange(steps + 1) * h, series, up,
                           {"static": t1 - t0, "build": t2 - t1, "dynamics": t_dyn}, steps,
                           coupler.solves, coupler.mb.signals.arrays(), coupler.info())
