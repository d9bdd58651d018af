"""Any pantograph on the fast catenary (``solver: {mode: fast_cosim}``): the fast solver's
linearised catenary (``fast.LinearModel`` without pantograph chains, stepped by the compiled
kernel) as the FE side of the validated co-simulation scheme of ``solver/cosim.py``, the
pantographs in their own Exudyn system (any kind: lumped, multibody, ...) as the MB side.

Per FE step t_n -> t_n+1 (Gauss-Seidel, FE first, the "strip" coupling of cosim.py):

1. each strip's motion over the step is predicted (cubic Hermite through its states at t_n-1 and
   t_n, extrapolated: ``cosim.extrapolate_motion``); the FE step evaluates the contact law in every
   Newton iteration against the wire's iterate and that predicted strip (its tangent in the
   low-rank Newton correction, as for the fast solver's own strips);
2. the interface element of each strip gets the wire's height, total and material velocity under
   the strip at t_n+1;
3. the MB side integrates [t_n, t_n+1] (DOPRI5, or generalized-alpha for a linkage: cosim's
   ``pantograph_solver``) with the contact force against the interface element;
4. the recorded force is the MB side's at t_n+1 (against the exact wire position there).

The pantograph physics is the Exudyn model's, unchanged; the catenary is the fast one (tensioned
beam, vertical coordinates), so friction is not modelled (as for ``mode: fast``). A pantograph
with flexible bodies is built in 3D in its system (``pantograph.own_system_dimensions``); it meets
the planar line at its strips' centres.
"""
from __future__ import annotations

import bisect
import time as _time

import exudyn as exu
import numpy as np

from ..catenary.cable2d import hermite
from ..catenary.statics import StaticSolution
from ..config.simulation import SimulationConfig
from ..pantograph import build_pantograph, own_system_dimensions
from . import fast_kernel as fk
from .cosim import PantographStrip, extrapolate_motion, mb_max_step, pantograph_solver
from .fast import Contact, FastCatenary, Integrator, LinearModel, cached_fast_catenary, load_kernel
from .result import RunResult, StripSeries
from .scaffold import RunScaffold, SignalRecorder


class _Sides:
    """The FE side (linear catenary, kernel arrays) and the MB side (Exudyn pantographs)."""

    def __init__(self, cfg: SimulationConfig, static: StaticSolution | FastCatenary):
        self.cfg = cfg
        self.model = model = LinearModel(cfg, static, chains=False)
        contacts = [Contact(model, cfg.contact, -1, 0.0, p.start + s.x_offset, cfg.speed)
                    for p, _, _ in model.pantographs for s in p.model.strips]
        self.integrator = Integrator(cfg, model, contacts)
        self.integrator.start()
        self.k = load_kernel(self.integrator, model, contacts)  # the compiled code loaded here, not in the steps
        self.SC = exu.SystemContainer()
        self.mb = self.SC.AddSystem()
        self.keep: list = []
        self.pantographs, self.strips = [], []
        for p, _, head in model.pantographs:
            ph = build_pantograph(self.mb, p.model, name=p.name, x0=p.start, speed=cfg.speed, head_height=head,
                                  keep=self.keep, rail_level=-cfg.catenary.contact_wire_height,
                                  dimensions=own_system_dimensions(p.model))
            self.pantographs.append(ph)
            self.strips += [PantographStrip(self.mb, cfg.contact, ph, sh, p.start + sh.x_offset, cfg.speed,
                                            cfg.solver.interpolation) for sh in ph.strips]
        self.mb.Assemble()
        node_x, chord, elem, ref = self.k.cw
        self._cw = (node_x, chord, elem, ref)
        # the same as Python lists for the per-step lookups
        self._node_x, self._chord = node_x.tolist(), chord.tolist()
        self._elem, self._ref = [tuple(r) for r in elem.tolist()], [tuple(r) for r in ref.tolist()]

    def wire_under_strip(self, c: int, t: float) -> tuple[float, float, float]:
        """(height m, total derivative d/dt y_w(x(t), t), material velocity m/s) under strip c.
        Scalar Python on lists (bisect, no numpy per call): called every step for every strip."""
        node_x, chord, elem, ref = self._cw
        q, v = self.k.vec[0], self.k.vec[1]
        x = self.strips[c].x(t)
        e = min(max(bisect.bisect_right(self._node_x, x) - 1, 0), len(chord) - 1)
        dx = self._node_x[e + 1] - self._node_x[e]
        n, dn, _ = hermite((x - self._node_x[e]) / dx, self._chord[e])
        d0, d1, d2, d3 = self._elem[e]
        r0, r1, r2, r3 = self._ref[e]
        y_nodes = (r0 + q[d0], r1 + q[d1], r2 + q[d2], r3 + q[d3])
        y = n[0] * y_nodes[0] + n[1] * y_nodes[1] + n[2] * y_nodes[2] + n[3] * y_nodes[3]
        slope = (dn[0] * y_nodes[0] + dn[1] * y_nodes[1] + dn[2] * y_nodes[2] + dn[3] * y_nodes[3]) / dx
        vw = n[0] * v[d0] + n[1] * v[d1] + n[2] * v[d2] + n[3] * v[d3]
        return float(y), float(vw + self.cfg.speed * slope), float(vw)


class _Coupler:
    """One coupled step at a time (module docstring), and what is recorded at the coupling times."""

    def __init__(self, sides: _Sides, scaffold: RunScaffold):
        self.s, self.scaffold, self.cfg = sides, scaffold, sides.cfg
        self.mb_solver, self.ss_mb, self.mb_method = pantograph_solver(sides.mb, self.cfg.solver, self.cfg.duration)
        self.mb_solver.InitializeSolver(sides.mb, self.ss_mb)
        self.hooks = [hk for ph in sides.pantographs for hk in ph.pre_step]
        self.signals = SignalRecorder(sides.pantographs)
        k, n_c = sides.k, len(sides.strips)
        self.rec = (np.zeros((1, n_c)), np.zeros((1, n_c)), np.zeros((1, len(k.up_dofs))))
        self.uplift = [k.vec[0][k.up_dofs].copy()]
        self.solves, self.t_mb = 0, 0.0
        self.mismatch = {"sq": 0.0, "n": 0, "max": 0.0}
        for c, st in enumerate(sides.strips):
            st.interface.start(0.0, *sides.wire_under_strip(c, 0.0))
            st.record(sides.mb, 0.0)
        self.signals.record(sides.mb)

    def step(self, n: int) -> str:
        """FE step n (t_n-1 -> t_n), then the MB window over it; returns why it failed, or ''."""
        s, h = self.s, self.cfg.solver.time_step
        t, k = n * h, s.k
        for c, st in enumerate(s.strips):
            k.ct[5][c] = extrapolate_motion(st.strip_history, t)
        status, _, solves = fk.run_steps(n, 1, k.p, k.vec, k.band, k.f0, k.ct, k.cw, k.cs, k.dr, k.ds, k.st,
                                         k.up_dofs, k.work, self.rec)
        self.solves += solves
        if status != fk.OK:
            return "Newton did not converge on the catenary side" if status == fk.NEWTON_FAILED else \
                "the catenary's solution is no longer finite"
        for c, st in enumerate(s.strips):
            st.interface.advance(t, *s.wire_under_strip(c, t))
        for hk in self.hooks:
            hk(s.mb, t)
        c0 = _time.perf_counter()
        self.mb_solver.it.startTime, self.mb_solver.it.endTime = t - h, t
        self.mb_solver.it.numberOfSteps = max(1, int(np.ceil(h / mb_max_step(self.cfg.solver) - 1e-9)))
        ok = self.mb_solver.SolveSteps(s.mb, self.ss_mb)
        self.t_mb += _time.perf_counter() - c0
        if not ok or abs(s.mb.systemData.GetTime() - t) > 1e-6 * h:
            return f"the pantograph side ({self.mb_method}) failed: step size collapsed or no convergence"
        for c, st in enumerate(s.strips):
            st.record(s.mb, t)
            d = abs(st.force - self.rec[0][0, c])  # action (the FE step's load) vs reaction
            self.mismatch["sq"] += d * d
            self.mismatch["n"] += 1
            self.mismatch["max"] = max(self.mismatch["max"], d)
        self.signals.record(s.mb)
        self.uplift.append(k.vec[0][k.up_dofs].copy())
        return "" if all(np.isfinite(st.force) for st in s.strips) else "the contact force is not finite"

    def info(self) -> dict:
        m = self.mismatch
        return {"mb_wall_time_s": self.t_mb, "mb_method": self.mb_method, "mb_max_step_s": mb_max_step(self.cfg.solver),
                "interpolation": self.cfg.solver.interpolation, "coupling": "strip",
                "coordinates": self.s.model.size, "bandwidth": self.s.integrator.lu.bandwidth,
                "force_mismatch_rms_N": float(np.sqrt(m["sq"] / max(m["n"], 1))), "force_mismatch_max_N": m["max"]}


def run(cfg: SimulationConfig, scaffold: RunScaffold, static: StaticSolution | None = None) -> RunResult:
    """Run one simulation: the fast catenary co-simulated with the Exudyn pantographs."""
    t0 = _time.perf_counter()
    catenary = cached_fast_catenary(cfg) if static is None else static
    t1 = _time.perf_counter()
    sides = _Sides(cfg, catenary)
    coupler = _Coupler(sides, scaffold)
    t2 = _time.perf_counter()
    h = cfg.solver.time_step
    steps = int(round(cfg.duration / h))
    for n in range(1, steps + 1):
        why = coupler.step(n)
        if why:
            coupler.mb_solver.FinalizeSolver(sides.mb, coupler.ss_mb)
            raise scaffold.diverged(n * h, why)
        scaffold.report(n, n * h)
    t_dyn = _time.perf_counter() - t2
    coupler.mb_solver.FinalizeSolver(sides.mb, coupler.ss_mb)
    model = sides.model
    up = np.array(coupler.uplift) + model.reference[model.uplift_dofs][None, :] - model.support_y_static[None, :]
    series = [StripSeries(st.pantograph.name, st.strip.name, st.strip.x_offset, np.array(st.forces),
                          np.array(st.heights)) for st in sides.strips]
    return scaffold.result(np.arange(steps + 1) * h, series, up,
                           {"static": t1 - t0, "build": t2 - t1, "dynamics": t_dyn}, steps, coupler.solves,
                           coupler.signals.arrays(), coupler.info())
