"""The co-simulations' coupler (``solver/cosim.py``: the catenary in Exudyn; ``solver/fast_cosim.py``:
the fast solver's catenary): the pantographs in an Exudyn system of their own (the MB side), met by
the catenary (the FE side) at the strips only, and what both co-simulations do the same.

Per FE step t_n -> t_n+1 (Gauss-Seidel, FE first), the FE side steps with each strip's contact law
evaluated against the strip's motion predicted over the step (``extrapolate_motion``); then the
MB side's window over the step (``PantographSide.window``): each strip's interface element gets the
wire under it at t_n+1 (``InterfaceElement``), the controllers' hooks run, the pantographs are
integrated from t_n to t_n+1 (DOPRI5, or generalized-alpha for a linkage: ``pantograph_solver``)
with the contact force against the interface element (``PantographStrip``), and the force at
t_n+1 is recorded, with its mismatch to the FE step's end load (``Mismatch``).

In 3D the interface element also carries the wire's lateral position (``InterfaceElement.lateral``)
and both sides evaluate the contact of the strip's head surface (width, crown, horns) with the
wire, ``contact.moving_contact.head_contact``: the law of the monolithic contact, one function.
"""
from __future__ import annotations

import time as _time
from dataclasses import dataclass, replace

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from ..config.simulation import ContactLaw, SolverSettings
from ..config.three_d import LateralInput
from ..contact.moving_contact import FLAT, HeadContact, contact_force, head_contact
from ..exudyn_settings import quiet_settings
from ..pantograph import PantographHandles, StripHandles
from ..pantograph.head3d import HeadProfile
from .monolithic import StripSeries3D, dynamic_settings
from .result import StripSeries
from .scaffold import SignalRecorder

_Q = exu.OutputVariableType.Coordinates
_QT = exu.OutputVariableType.Coordinates_t


def _hermite(s: float, h: float, a0: float, d0: float, a1: float, d1: float) -> float:
    """The cubic Hermite through (a0, rate d0) at s = 0 and (a1, d1) at s = 1 over a window of h
    seconds: the cable's shape functions (catenary/cable2d.hermite) on time, written out in the
    order the co-simulation was validated with (hermite() itself moves the trailing minimum by
    3e-9 relative: round-off at the edge of contact loss)."""
    s2, s3 = s * s, s * s * s
    return ((2 * s3 - 3 * s2 + 1) * a0 + (s3 - 2 * s2 + s) * h * d0
            + (-2 * s3 + 3 * s2) * a1 + (s3 - s2) * h * d1)


class InterfaceElement:
    """The piece of contact wire under one strip, as the MB side sees it: its height is
    prescribed, interpolated in time between the FE states at the ends of the current window.

    ``y`` is the wire height under the moving strip, y_w(x(t), t); its time derivative is the
    material velocity plus the convective term V * dy_w/dx (83 m/s times a slope of a few
    permille is larger than the wire's own velocity, so Hermite needs it). The contact damping
    acts on the material velocity, as in the monolithic solver; that one is interpolated linearly.
    """

    def __init__(self, interpolation: str):
        self.hermite = interpolation == "hermite"
        self.t0 = self.t1 = 0.0
        self.y0 = self.y1 = self.d0 = self.d1 = self.v0 = self.v1 = 0.0
        # the lateral field (3D): position z_w(x(t), t), its total derivative, material velocity
        self.z0 = self.z1 = self.dz0 = self.dz1 = self.vz0 = self.vz1 = 0.0

    def start(self, t: float, y: float, dydt: float, v: float,
              z: float = 0.0, dzdt: float = 0.0, vz: float = 0.0) -> None:
        self.t0 = self.t1 = t
        self.y0 = self.y1 = y
        self.d0 = self.d1 = dydt
        self.v0 = self.v1 = v
        self.z0 = self.z1 = z
        self.dz0 = self.dz1 = dzdt
        self.vz0 = self.vz1 = vz

    def advance(self, t1: float, y1: float, dydt1: float, v1: float,
                z1: float = 0.0, dzdt1: float = 0.0, vz1: float = 0.0) -> None:
        """Next window: [previous end, t1]."""
        self.t0, self.y0, self.d0, self.v0 = self.t1, self.y1, self.d1, self.v1
        self.t1, self.y1, self.d1, self.v1 = t1, y1, dydt1, v1
        self.z0, self.dz0, self.vz0 = self.z1, self.dz1, self.vz1
        self.z1, self.dz1, self.vz1 = z1, dzdt1, vz1

    def lateral(self, t: float) -> tuple[float, float]:
        """Wire lateral position (m) and material lateral velocity (m/s) at t in the window: the
        same interpolation as the height."""
        return self._at(t, self.z0, self.dz0, self.z1, self.dz1, self.vz0, self.vz1)

    def height(self, t: float) -> tuple[float, float]:
        """Wire height (m) and material vertical velocity (m/s) at t in the window."""
        return self._at(t, self.y0, self.d0, self.y1, self.d1, self.v0, self.v1)

    def _at(self, t: float, a0: float, d0: float, a1: float, d1: float, v0: float, v1: float) -> tuple[float, float]:
        """A position (its total derivative d) and material velocity v, given at the window's ends, at t."""
        h = self.t1 - self.t0
        if h <= 0.0:
            return a1, v1
        s = min(max((t - self.t0) / h, 0.0), 1.0)
        v = v0 + s * (v1 - v0)
        if not self.hermite:
            return a0 + s * (a1 - a0), v
        return _hermite(s, h, a0, d0, a1, d1), v


def extrapolate_motion(history: list[tuple[float, float, float]], t: float) -> tuple[float, float]:
    """(position, velocity) at t beyond the last of ``history`` = [(t, y, v), ...]: the cubic Hermite
    through the last two states, extrapolated (exact for a cubic motion, O(h^4) for a smooth one;
    O(h^3) over a step where the contact force has a kink); linear from a single state."""
    t1, y1, v1 = history[-1]
    if len(history) == 1:
        return y1 + v1 * (t - t1), v1
    t0, y0, v0 = history[-2]
    h = t1 - t0
    s = (t - t0) / h
    s2 = s * s
    v = (6 * s2 - 6 * s) * (y0 - y1) / h + (3 * s2 - 4 * s + 1) * v0 + (3 * s2 - 2 * s) * v1
    return _hermite(s, h, y0, v0, y1, v1), v


class PantographStrip:
    """One contact strip on the MB side: its interface element, the contact force on the strip
    against it, the strip's recent states (to predict its motion over the coming FE step)."""

    def __init__(self, mb: exu.MainSystem, law: ContactLaw, pantograph: PantographHandles, strip: StripHandles,
                 x0: float, speed: float, interpolation: str, head: HeadProfile = FLAT,
                 lateral: LateralInput | None = None):
        self.law, self.pantograph, self.strip = law, pantograph, strip
        self.x0, self.speed = x0, speed
        # 3D: the head surface across the track and the pantograph's centre line (planar: flat, z = 0)
        self.head, self.lateral = head, (lateral if lateral is not None else LateralInput())
        self.spatial = head is not FLAT
        self.rows3d: list[tuple[float, int, float]] = []  # 3D: (u m, zone, lateral force N) per record
        self.interface = InterfaceElement(interpolation)
        self.force = 0.0            # N, contact force at the last coupling time
        self.previous = None        # N, the one before (for the force predictor)
        self.forces: list[float] = []
        self.heights: list[float] = []
        # strip (t, y, v) at the last two coupling times, for the "strip" coupling's prediction of
        # the strip over the coming FE step (its error enters the wire's load times k_c)
        self.strip_history: list[tuple[float, float, float]] = []
        self._sn, self._sref = strip.node, strip.reference_y
        self._sc = -1 if mb.GetNode(strip.node).get('numberOfODE2Coordinates', 0) == 1 else strip.coordinate
        # the contact law as the force of a coordinate spring-damper to a ground coordinate (it was a
        # coordinate load): Exudyn hands the law the strip's displacement and velocity, which the
        # load's function had to ask for (two GetNodeOutput calls per evaluation). Measured on 100 m of
        # the multibody fast run: the law is called 17.8 times per strip and step instead of 11.5 (a
        # connector's function also enters Exudyn's Newton matrix; a load's does not), the dynamics
        # take 10-14 % less, the statistics move by 2e-6 (lumped pantographs: unchanged)
        ground = mb.AddNode(eii.NodePointGround(visualization=eii.VNodePointGround(show=False)))
        on_ground = mb.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=ground, coordinate=0))
        mb.AddObject(eii.ObjectConnectorCoordinateSpringDamper(
            markerNumbers=[on_ground, strip.marker], stiffness=0.0, damping=0.0,
            springForceUserFunction=self._contact_law,
            visualization=eii.VObjectConnectorCoordinateSpringDamper(show=False)))

    def x(self, t: float) -> float:
        return self.x0 + self.speed * t

    def strip_state(self, mb: exu.MainSystem) -> tuple[float, float]:
        q, v = mb.GetNodeOutput(self._sn, _Q), mb.GetNodeOutput(self._sn, _QT)
        if self._sc >= 0:  # a node with one coordinate returns a float
            q, v = q[self._sc], v[self._sc]
        return self._sref + q, v

    def contact(self, mb: exu.MainSystem, t: float) -> tuple[float, float]:
        """(normal force N, strip height m) against the interface element at time t."""
        ys, vs = self.strip_state(mb)
        return self._force(t, ys, vs), ys

    def _force(self, t: float, ys: float, vs: float) -> float:
        """Vertical force (N) of a strip at height ys moving at vs against the interface element at t."""
        yw, vw = self.interface.height(t)
        if not self.spatial:
            return contact_force(self.law, ys - yw, vs - vw)
        return self.head_contact(t, ys, vs).vertical

    def head_contact(self, t: float, ys: float, vs: float) -> HeadContact:
        """3D: the contact of the head surface with the interface element at t."""
        yw, vw = self.interface.height(t)
        zw, vzw = self.interface.lateral(t)
        return head_contact(self.law, self.head, ys, vs, yw, zw, vw, vzw, self.lateral.at(t), self.lateral.rate(t))

    def _contact_law(self, mb, t, item, displacement, velocity, stiffness, damping, offset):
        """The contact force on the strip (positive: pushing it down) at its displacement and velocity."""
        return self._force(t, self._sref + displacement, velocity)

    def record(self, mb: exu.MainSystem, t: float) -> None:
        """The coupling time t: the contact force and strip state there."""
        f, ys = self.contact(mb, t)
        self.previous, self.force = self.force, f
        self.strip_history = self.strip_history[-1:] + [(t, *self.strip_state(mb))]
        self.forces.append(f)
        self.heights.append(ys)
        if self.spatial:
            hc = self.head_contact(t, *self.strip_state(mb))
            self.rows3d.append((hc.u, hc.zone, hc.lateral))

    def series(self) -> StripSeries:
        """What is recorded of the strip: in 3D also where the wire ran on the head."""
        args = (self.pantograph.name, self.strip.name, self.strip.x_offset, np.array(self.forces),
                np.array(self.heights))
        if not self.spatial:
            return StripSeries(*args)
        rows = np.array(self.rows3d, dtype=float).reshape(-1, 3)
        return StripSeries3D(*args, lateral=rows[:, 0], zone=rows[:, 1].astype(int), lateral_force=rows[:, 2],
                             head=self.head)


def mb_settings(solver: SolverSettings, end_time: float) -> exu.SimulationSettings:
    """Explicit DOPRI5 with automatic step size, at most ``mb_max_step``."""
    h = solver.time_step
    ss = quiet_settings()
    ti = ss.timeIntegration
    ti.startTime, ti.endTime = 0.0, end_time
    # the solver's largest step is fixed at initialisation as endTime / numberOfSteps
    ti.numberOfSteps = max(1, int(np.ceil(end_time / mb_max_step(solver) - 1e-9)))
    ti.solverType = exu.DynamicSolverType.DOPRI5
    ti.automaticStepSize = True
    ti.relativeTolerance = solver.mb_tolerance
    ti.absoluteTolerance = solver.mb_tolerance
    ti.initialStepSize = mb_max_step(solver)
    ti.minimumStepSize = 1e-9
    ss.solution.sensors.writePeriod = h
    return ss


def pantograph_solver(mb: exu.MainSystem, solver: SolverSettings, end_time: float):
    """(solver, settings, name) for the MB side. Explicit DOPRI5 unless the system has joints:
    Exudyn's explicit solvers cannot integrate algebraic constraints (only coordinate constraints
    to ground are eliminated), so a linkage pantograph is integrated by implicit generalized-alpha
    at a fixed sub-step ``mb_max_step`` instead, still window by window."""
    if mb.systemData.AEsize() == 0:
        return exu.MainSolverExplicit(), mb_settings(solver, end_time), "DOPRI5"
    sub = replace(solver, time_step=mb_max_step(solver))
    ss = dynamic_settings(sub, end_time)
    ss.linearSolver.solverType = exu.LinearSolverType.EXUdense  # a few dozen coordinates
    return exu.MainSolverImplicitSecondOrder(), ss, "generalized-alpha"


def mb_max_step(solver: SolverSettings) -> float:
    return solver.mb_max_step if solver.mb_max_step is not None else solver.time_step / 4


@dataclass
class Mismatch:
    """Action vs reaction at the coupling times: the FE step's load at its end vs the MB side's
    force there (N), per strip and step."""

    sq: float = 0.0
    n: int = 0
    largest: float = 0.0

    def add(self, d: float) -> None:
        d = abs(d)
        self.sq += d * d
        self.n += 1
        self.largest = max(self.largest, d)

    def info(self) -> dict:
        return {"force_mismatch_rms_N": float(np.sqrt(self.sq / max(self.n, 1))), "force_mismatch_max_N": self.largest}


class PantographSide:
    """The MB side of a co-simulation, window by window: the pantographs' system, its solver, their
    strips (``PantographStrip``), the controllers' hooks, the signals, the mismatch record."""

    def __init__(self, mb: exu.MainSystem, pantographs: list[PantographHandles], strips: list[PantographStrip],
                 solver: SolverSettings, duration: float, wire_at_start: list[tuple[float, ...]]):
        self.mb, self.strips, self.settings = mb, strips, solver
        self.steps = 0
        # ``wire_at_start``: per strip the wire under it at t = 0 (``InterfaceElement.start``'s
        # arguments). The interface elements start there before the MB solver is initialised: an
        # implicit MB side computes its initial accelerations with the contact force against them
        # (started after, a linkage saw the wire at y = 0 and began 35 N off the monolithic run)
        for st, wire in zip(strips, wire_at_start, strict=True):
            st.interface.start(0.0, *wire)
        mb.SetPreStepUserFunction(self._count_step)
        self.solver, self.ss, self.method = pantograph_solver(mb, solver, duration)
        self.solver.InitializeSolver(mb, self.ss)
        self.hooks = [hk for ph in pantographs for hk in ph.pre_step]
        self.signals = SignalRecorder(pantographs)
        self.mismatch = Mismatch()
        self.wall_time, self.t = 0.0, float("nan")

    def _count_step(self, mb_, t):
        self.steps += 1
        return True

    def record(self, t: float) -> None:
        """The coupling time t: each strip's contact force and state there, the signals."""
        self.t = t  # the last coupling time recorded
        for st in self.strips:
            st.record(self.mb, t)
        self.signals.record(self.mb)

    def window(self, t_start: float, t_end: float, applied: list[float]) -> str:
        """Integrate [t_start, t_end] (the interface elements advanced to t_end), record at t_end and
        each strip's mismatch to ``applied``, the FE step's end load (N); returns why it failed, or ''."""
        mb, h = self.mb, self.settings.time_step
        for hk in self.hooks:
            hk(mb, t_end)
        c0 = _time.perf_counter()
        self.solver.it.startTime, self.solver.it.endTime = t_start, t_end
        self.solver.it.numberOfSteps = max(1, int(np.ceil((t_end - t_start) / mb_max_step(self.settings) - 1e-9)))
        ok = self.solver.SolveSteps(mb, self.ss)
        self.wall_time += _time.perf_counter() - c0
        if not ok or abs(mb.systemData.GetTime() - t_end) > 1e-6 * h:
            return f"the pantograph side ({self.method}) failed: step size collapsed or no convergence"
        self.record(t_end)
        for st, f in zip(self.strips, applied):
            self.mismatch.add(st.force - f)
        return "" if all(np.isfinite(st.force) for st in self.strips) else "the contact force is not finite"

    def finish(self) -> None:
        self.solver.FinalizeSolver(self.mb, self.ss)

    def info(self) -> dict:
        return {"mb_wall_time_s": self.wall_time, "mb_steps": self.steps, "mb_max_step_s": mb_max_step(self.settings),
                "mb_method": self.method, "interpolation": self.settings.interpolation, **self.mismatch.info()}
