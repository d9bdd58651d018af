"""Split-solver co-simulation: the catenary (FE) and the pantographs (MB) in two Exudyn systems,
planar or 3D (the 3D ANCF catenary, the 3D pantograph, the head-surface contact on both sides:
``contact.moving_contact.head_contact``; the interface element carries the wire's lateral position too).

FE side: the catenary, implicit Newmark / generalized-alpha (as ``solver.integrator`` says) at a
fixed step h = ``solver.time_step`` (no adaptive retry: a retried step would need the MB window
redone). The coupling runs between FE steps, in the FE solver's pre-step function: calling
``SolveSteps`` once per FE step works but recomputes the modified-Newton Jacobian at every call
(0.55 s per step on the 55 m line, vs 6 ms for a step). MB side: the pantographs, explicit DOPRI5
with automatic step size (at most ``mb_max_step``, default h/4), integrated over each FE interval
[t_n, t_n+1] as its own ``SolveSteps`` window, so its steps land on every FE step time. A
pantograph with joints (the multibody linkage) goes to implicit generalized-alpha at fixed
sub-steps instead: see ``coupling.pantograph_solver``.

Coupling (Gauss-Seidel, FE first), per FE step n:

1. FE: one implicit step t_n -> t_n+1. Each strip's load on the contact wire (a LoadForceVector on
   a MarkerBodyPosition re-targeted to the CW element under the strip at t_n+1) is the contact law
   evaluated in every Newton iteration against the wire's iterate and the strip's *predicted*
   state at t_n+1 (cubic Hermite through the strip states at t_n-1 and t_n, extrapolated):
   the FE step sees the contact as the monolithic solver does, stiffness, contact loss and
   re-contact included, and only the strip's motion over one step is predicted.
2. The interface element of each strip (the piece of CW under it) gets the wire height and
   velocity under the strip at t_n+1; over [t_n, t_n+1] its height is interpolated (linear, or
   cubic Hermite on the heights and their total time derivatives at both ends).
3. MB: controllers' pre-step hooks, then DOPRI5 from t_n to t_n+1 with the contact force
   F = contact_force(gap, rate) evaluated against the interface element at every RK stage.
4. F_n+1 = the contact force at the window's end (t_n+1), from the MB state and the exact FE
   wire position there: the recorded result. It differs from the FE step's end load by k_c times
   the strip's prediction error (reported as ``info["force_mismatch_*"]``).

Earlier schemes, kept for comparison (``coupling=``): "force" loads the wire with the force
extrapolated to t_n+1 from the two last end values, F* = 2 F_n - F_n-1 (clipped at 0; F_n if either
is 0), "lagged" with F_n (one step late: a first-order coupling error). Both apply a force fixed
over the FE step, so the wire does not feel the contact stiffness and a contact loss or re-contact
reaches it a step late; on the two-pantograph case that left the trailing pantograph's minimum,
at the edge of contact loss, 32 % off the monolithic run (docs/cosimulation.md).
"""
from __future__ import annotations

import time as _time
from dataclasses import dataclass

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from ..catenary.builder import build_catenary
from ..catenary.cable3d import cable_element
from ..catenary.handles import CatenaryHandles, WireHandles
from ..catenary.statics import StaticSolution
from ..config.simulation import ContactLaw, SimulationConfig
from ..config.three_d import LateralInput
from ..contact.moving_contact import FLAT, contact_force, head_contact
from ..pantograph import PantographHandles, StripHandles, build_pantograph, own_system_dimensions
from ..pantograph.head3d import HeadProfile
from .coupling import PantographSide, PantographStrip, extrapolate_motion
from .monolithic import dynamic_settings, head_profiles, set_initial_state, touch_height
from .result import RunResult
from .drawing import describe_system, unloaded_heights
from .scaffold import RunScaffold
from .start import StaticStart, static_start

_POS = exu.OutputVariableType.Position
_VEL = exu.OutputVariableType.Velocity
_SLOPE = exu.OutputVariableType.Director1
# how the FE step sees the contact: "strip" evaluates the contact law in the FE Newton loop against
# the strip's predicted motion; "force" loads the wire with the force extrapolated from the last two
# coupling times (2 F_n - F_n-1); "lagged" with the last one, F_n
COUPLINGS = ("strip", "force", "lagged")


class CoupledStrip(PantographStrip):
    """One contact strip: its contact load on the FE side, its interface element and contact
    force on the MB side."""

    def __init__(self, fe: exu.MainSystem, mb: exu.MainSystem, law: ContactLaw, wire: WireHandles,
                 pantograph: PantographHandles, strip: StripHandles, x0: float, speed: float,
                 interpolation: str, coupling: str = "strip", head: HeadProfile = FLAT,
                 lateral: LateralInput | None = None):
        super().__init__(mb, law, pantograph, strip, x0, speed, interpolation, head, lateral)
        self.wire, self.coupling = wire, coupling
        self.applied = 0.0          # N, the wire's load at the end of the last FE step
        self.element, self.local = wire.element_at(x0)
        self.fe_marker = fe.AddMarker(eii.MarkerBodyPosition(bodyNumber=self.element,
                                                             localPosition=[self.local, 0.0, 0.0]))
        implicit = {'loadVectorUserFunction': self._on_wire} if coupling == "strip" else {}
        self.fe_load = fe.AddLoad(eii.LoadForceVector(markerNumber=self.fe_marker, loadVector=[0.0, 0.0, 0.0],
                                                      visualization={'show': False}, **implicit))

    # -- FE side ------------------------------------------------------------------------------
    def load_wire(self, fe: exu.MainSystem, t_end: float) -> None:
        """Put the current force on the CW at the strip's position at the end of the coming step."""
        e, s = self.wire.element_at(self.x(t_end))
        if e != self.element:
            self.element = e
            fe.SetMarkerParameter(self.fe_marker, 'bodyNumber', e)
        fe.SetMarkerParameter(self.fe_marker, 'localPosition', [s, 0.0, 0.0])
        self.local = s
        if self.coupling == "strip":
            return  # the load user function evaluates the contact law in every Newton iteration
        f = self.force
        if self.coupling == "force" and self.previous is not None and self.previous > 0.0 and f > 0.0:
            f = max(2.0 * f - self.previous, 0.0)  # linear extrapolation to the step's end, t_n+1
        fe.SetLoadParameter(self.fe_load, 'loadVector', [self.law.friction * f, f, 0.0])
        self.applied = f

    def wire_load_at_step_end(self, t: float, wire_y: float, wire_v: float, *lateral: float) -> float:
        """The vertical force the FE step that ended at t put on the wire (N). ``lateral``: in 3D,
        the wire's (z, dz/dt, material vz) there."""
        if self.coupling != "strip":
            return self.applied
        ys, vs = extrapolate_motion(self.strip_history, t)
        if not self.spatial:
            return contact_force(self.law, ys - wire_y, vs - wire_v)
        return head_contact(self.law, self.head, ys, vs, wire_y, lateral[0], wire_v, lateral[2],
                            self.lateral.at(t), self.lateral.rate(t)).vertical

    def _on_wire(self, fe, t, load):
        # implicit on the FE side: the contact law against the wire's current Newton iterate and the
        # strip's predicted state at t (the step's end), as the monolithic solver evaluates it
        # against the strip's iterate; contact loss and re-contact happen inside the FE step
        ys, vs = extrapolate_motion(self.strip_history, t)
        lp = [self.local, 0.0, 0.0]
        if self.spatial:  # on the head surface across the track, as the monolithic 3D contact
            rw = fe.GetObjectOutputBody(self.element, _POS, localPosition=lp)
            vw = fe.GetObjectOutputBody(self.element, _VEL, localPosition=lp)
            hc = head_contact(self.law, self.head, ys, vs, rw[1], rw[2], vw[1], vw[2],
                              self.lateral.at(t), self.lateral.rate(t))
            return [self.law.friction * hc.normal, hc.vertical, hc.lateral]
        yw = fe.GetObjectOutputBody(self.element, _POS, localPosition=lp)[1]
        vw = fe.GetObjectOutputBody(self.element, _VEL, localPosition=lp)[1]
        f = contact_force(self.law, ys - yw, vs - vw)
        return [self.law.friction * f, f, 0.0]

    def wire_under_strip(self, fe: exu.MainSystem, t: float) -> tuple[float, ...]:
        """(height m, total derivative d/dt y_w(x(t), t) m/s, material velocity m/s) in the FE state;
        in 3D followed by the same three of the lateral position z_w."""
        e, s = self.wire.element_at(self.x(t))
        lp = [s, 0.0, 0.0]
        r = fe.GetObjectOutputBody(e, _POS, localPosition=lp)
        v = fe.GetObjectOutputBody(e, _VEL, localPosition=lp)
        r1 = fe.GetObjectOutputBody(e, _SLOPE, localPosition=lp)
        out = (r[1], v[1] + self.speed * r1[1] / r1[0], v[1])
        if not self.spatial:
            return out
        return out + (r[2], v[2] + self.speed * r1[2] / r1[0], v[2])

@dataclass
class CosimSystems:
    """The two Exudyn systems of a co-simulation and the strips that couple them."""

    SC: exu.SystemContainer
    fe: exu.MainSystem
    mb: exu.MainSystem
    catenary: CatenaryHandles
    pantographs: list[PantographHandles]
    strips: list[CoupledStrip]
    start: StaticStart
    keep: list
    t_build: float


def build_cosim(cfg: SimulationConfig, static: StaticSolution | None, coupling: str) -> CosimSystems:
    """Static start, then the catenary (FE) and the pantographs (MB) in two systems, assembled."""
    start = static_start(cfg, static)
    t1 = _time.perf_counter()
    SC = exu.SystemContainer()
    fe = SC.AddSystem()
    mb = SC.AddSystem()
    cat: CatenaryHandles = build_catenary(fe, cfg.catenary, start.static.geometry, start.static.form,
                                          start.static.cw_profile, start.static.mw_profile, n_probes=0,
                                          cable=cable_element(cfg.dimensions),
                                          reduced_integration=cfg.solver.reduced_integration)
    set_initial_state(fe, cat, start.static, start.state)
    keep = list(cat.keep_alive)
    pantos: list[PantographHandles] = []
    strips: list[CoupledStrip] = []
    for p, head in zip(cfg.pantographs, start.head_heights):
        # 3D: the strips' real width and horns, the head raised where a crowned strip touches
        profiles = head_profiles(p, cat)
        head -= touch_height(p, start.static, profiles)
        dims = 3 if cfg.dimensions == 3 else own_system_dimensions(p.model)
        ph = build_pantograph(mb, p.model, name=p.name, x0=p.start, speed=cfg.speed, head_height=head, keep=keep,
                              rail_level=-cfg.catenary.contact_wire_height, dimensions=dims)
        pantos.append(ph)
        for sh, prof in zip(ph.strips, profiles):
            strips.append(CoupledStrip(fe, mb, cfg.contact, cat.contact_wire, ph, sh, p.start + sh.x_offset,
                                       cfg.speed, cfg.solver.interpolation, coupling, prof, p.lateral))
    fe.Assemble()
    mb.Assemble()
    return CosimSystems(SC, fe, mb, cat, pantos, strips, start, keep, _time.perf_counter() - t1)


def fe_settings(cfg: SimulationConfig, scaffold: RunScaffold) -> exu.SimulationSettings:
    """The catenary side: the monolithic solver's settings at a fixed step, a laxer Newton refresh."""
    ss_fe = dynamic_settings(cfg.solver, cfg.duration)
    scaffold.write_solution(ss_fe)
    # fixed FE step: a retried (smaller) step would need the MB window redone
    ss_fe.timeIntegration.adaptiveStep = False
    # The contact load is not in the FE Jacobian and (with the fixed-force couplings) jumps between
    # steps, so modified Newton's first iterations contract less; with the default test (0.5, 8) the
    # "force" coupling refreshed the ~0.55 s Jacobian 9-10 times in 240 steps under the multibody
    # pantograph (3x the monolithic cost), with (0.9, 12) once, at the same tolerance.
    ss_fe.timeIntegration.newton.modifiedNewtonContractivity = 0.9
    ss_fe.timeIntegration.newton.maxModifiedNewtonIterations = 12
    return ss_fe


class _Coupler:
    """Steps 2-4 of the scheme after every FE step (see the module docstring), from the FE
    solver's pre-step function, and what is recorded at the coupling times."""

    def __init__(self, c: CosimSystems, cfg: SimulationConfig, scaffold: RunScaffold):
        self.c, self.cfg, self.scaffold = c, cfg, scaffold
        self.h = cfg.solver.time_step
        self.mb = PantographSide(c.mb, c.pantographs, c.strips, cfg.solver, cfg.duration,
                                 [st.wire_under_strip(c.fe, 0.0) for st in c.strips])
        self.support_nodes = [sa.node for sa in c.catenary.steady_arms]
        self.times: list[float] = []
        self.uplift: list[np.ndarray] = []
        self.why, self.t = "", 0.0

    def start(self) -> None:
        self.record(0.0)

    def record(self, t: float) -> None:
        self.times.append(t)
        self.mb.record(t)
        self._record_uplift()

    def _record_uplift(self) -> None:
        self.uplift.append(np.array([self.c.fe.GetNodeOutput(n, exu.OutputVariableType.Displacement)[1]
                                     for n in self.support_nodes]))

    def mb_window(self, t_end: float) -> bool:
        """Steps 2-4 for the FE step that just ended at t_end (the FE state is at t_end)."""
        applied = []
        for st in self.c.strips:
            w = st.wire_under_strip(self.c.fe, t_end)
            st.interface.advance(t_end, *w)
            applied.append(st.wire_load_at_step_end(t_end, w[0], w[2], *w[3:]))
        self.why = self.mb.window(self.times[-1], t_end, applied)
        if self.mb.t != t_end:  # the window did not get there: nothing recorded
            return False
        self.times.append(t_end)
        self._record_uplift()
        self.t = t_end
        return not self.why

    def fe_pre_step(self, fe_, t_next):
        # called before each FE step with t_next = its END time; the FE state is the previous
        # step's end, t_n: finish the coupling of the step that ended there, then load the wire
        if t_next > self.times[-1] + 1.5 * self.h:
            if not self.mb_window(t_next - self.h):
                return False
            self.scaffold.report(len(self.times) - 1, self.times[-1])
        for st in self.c.strips:
            st.load_wire(fe_, t_next)
        return True

    def info(self, fe_solver, coupling: str) -> dict:
        dims = {"dimensions": 3} if self.cfg.dimensions == 3 else {}
        return {**self.mb.info(), "fe_jacobians": int(fe_solver.it.newtonJacobiCount), "coupling": coupling, **dims}


def run(cfg: SimulationConfig, scaffold: RunScaffold, static: StaticSolution | None = None,
        coupling: str = "strip") -> RunResult:
    """Run one simulation as an FE-MB co-simulation. Same result as the monolithic solver; the
    solution file holds the catenary system only. ``static``: a form-found catenary to reuse (it
    is left unchanged). ``coupling``: how the FE step sees the contact (:data:`COUPLINGS`)."""
    if coupling not in COUPLINGS:
        raise ValueError(f"coupling must be one of {COUPLINGS}, not {coupling!r}")
    c = build_cosim(cfg, static, coupling)
    drawing = (describe_system(c.fe, cfg, c.catenary, c.pantographs, unloaded_heights(c.start.static), bodies=False)
               if scaffold.solution_file else None)  # the solution file holds the FE system only
    ss_fe = fe_settings(cfg, scaffold)
    coupler = _Coupler(c, cfg, scaffold)
    coupler.start()
    c.fe.SetPreStepUserFunction(coupler.fe_pre_step)
    fe_solver = exu.MainSolverImplicitSecondOrder()
    loop_start = _time.perf_counter()
    outcome = {"ok": True, "why": ""}
    with scaffold.solving(outcome):
        outcome["ok"] = fe_solver.SolveSystem(c.fe, ss_fe)
        if outcome["ok"] and not coupler.why:
            outcome["ok"] = coupler.mb_window(c.fe.systemData.GetTime())  # the last FE step's MB window
    t_dyn = _time.perf_counter() - loop_start
    coupler.mb.finish()
    h = cfg.solver.time_step
    if not outcome["ok"] or coupler.why or abs(coupler.times[-1] - cfg.duration) > 0.5 * h:
        raise scaffold.diverged(coupler.t, coupler.why or outcome["why"] or "Newton did not converge on the catenary side")
    scaffold.keep_solution()

    t = np.array(coupler.times)
    up = np.array(coupler.uplift) - c.start.static_support_dy[None, :]
    series = [st.series() for st in c.strips]
    return scaffold.result(t, series, up, {"static": c.start.wall_time, "build": c.t_build, "dynamics": t_dyn},
                           int(fe_solver.it.currentStepIndex), int(fe_solver.it.newtonStepsCount),
                           coupler.mb.signals.arrays(), coupler.info(fe_solver, coupling), drawing=drawing)
