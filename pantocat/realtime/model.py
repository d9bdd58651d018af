"""The fast catenary stepped one period at a time from outside: the fast solver's planar model
without pantograph chains (``fast.model.LinearModel(..., chains=False)``, as the fast co-simulation
uses it) and its compiled step (``fast.step.run_steps`` one step per call).

What it takes from the fast solver, and nothing more: the model (``case.line_model(...,
chains=False)``, a ``LinearModel`` or in 3D a ``LineModel3D``: ``pantographs``, ``heads``,
``uplift_dofs``, ``reference``, ``support_y_static``), the kernel records (``records.kernel``: the
load vector ``f0``, the outside strips' ``strips.ext``, ``wire`` and ``state``), the start
(``integrator.start``) and the loaded compiled step (``case.load_kernel``).

A force-driven rig: the measured force of each strip is a load on the contact wire through the
element's Hermite shape functions at the strip (its virtual work), added to ``f0`` (the load at the
end of the step) before each step; the kernel's own contacts are kept out of reach. A
displacement-driven rig: the strip's height and rate go to ``strips.ext`` and the kernel's penalty
contact gives the force, as in the fast co-simulation. In 3D the exchange is the same, vertical: the
wire's height, rate and slope under each strip's centre (its lateral position is not sent).
"""
from __future__ import annotations

import bisect
from collections.abc import Iterator
from dataclasses import replace

import numpy as np

from ..catenary.cable2d import hermite
from ..config.realtime import RealtimeSettings
from ..config.simulation import SimulationConfig
from ..pantograph import mean_contact_force
from ..solver.fast import records, step
from ..solver.fast.case import StripOnWire, failure, line_model, load_kernel
from ..solver.fast.integrator import Integrator, start
from ..solver.fast.model import LinearModel

OUT_OF_REACH = -1e3  # m: a strip height far below the wire: the kernel's contact carries nothing


class _Loaded:
    """The model with another load vector, for the start accelerations (``integrator.start``)."""

    def __init__(self, model: LinearModel, f: np.ndarray):
        self._model, self.f = model, f

    def __getattr__(self, name: str):
        return getattr(self._model, name)


def loop_config(cfg: SimulationConfig) -> SimulationConfig:
    """The simulation with the loop's settings (the block's, or the defaults) and its time step,
    one period."""
    rt = cfg.realtime or RealtimeSettings()
    return replace(cfg, realtime=rt, solver=replace(cfg.solver, time_step=rt.period))


class LoopCatenary:
    """The catenary of one simulation for the loop (module docstring): ``step(n, values, rates)``
    takes it from t_n-1 to t_n, ``wire(t)`` is the contact wire under each strip."""

    def __init__(self, cfg: SimulationConfig):
        self.cfg = cfg = loop_config(cfg)
        self.h, self.speed, self.drive = cfg.solver.time_step, cfg.speed, cfg.realtime.drive
        self.model = model = line_model(cfg, None, chains=False)  # 3D: the linear line, heads across the track
        self.strips = [(p, s) for p, _, _ in model.pantographs for s in p.model.strips]
        self.x0 = [p.start + s.x_offset for p, s in self.strips]
        self.mean = [mean_contact_force(p.model, cfg.speed) / len(p.model.strips) for p, _ in self.strips]
        self.head0 = [head for p, _, head in model.pantographs for _ in p.model.strips]
        self.integrator = Integrator(cfg, model)
        k = self.k = records.kernel(self.integrator, model, self._outside_strips())
        self.base = k.f0.copy()
        wire = k.wire
        self._node_x, self._chord = wire.node_x.tolist(), wire.chord.tolist()
        self._elem, self._ref = [tuple(r) for r in wire.dofs.tolist()], [tuple(r) for r in wire.reference.tolist()]
        self.start_values = self.mean if self.drive == "force" else self.head0
        self.apply(0.0, self.start_values, [0.0] * len(self.x0))
        start(k, _Loaded(model, k.f0))
        self.run_steps = load_kernel(k)  # the compiled step loaded before the first deadline
        self.rec = records.records(1, len(self.x0), len(k.uplift_dofs))
        self.iterations = 0

    def _outside_strips(self) -> list[StripOnWire]:
        """The strips moved from outside; in 3D with their heads and centre lines (the vertical
        exchange is the same: a displacement-driven rig's strip meets the wire where it runs on the head)."""
        if self.cfg.dimensions != 3:
            return [StripOnWire(-1, 0.0, x) for x in self.x0]
        heads = [h for p, _, _ in self.model.pantographs for h in self.model.heads(p)]
        return [StripOnWire(-1, 0.0, x, h, p.lateral) for x, h, (p, _) in zip(self.x0, heads, self.strips)]

    def _element(self, x: float) -> tuple[int, tuple, tuple, float]:
        e = min(max(bisect.bisect_right(self._node_x, x) - 1, 0), len(self._chord) - 1)
        dx = self._node_x[e + 1] - self._node_x[e]
        return e, hermite((x - self._node_x[e]) / dx, self._chord[e])[:2], self._elem[e], dx

    def apply(self, t: float, values: list[float], rates: list[float]) -> None:
        """The rig's measurement as the catenary's input at t: strip forces as loads, or strip motion."""
        k = self.k
        if self.drive == "displacement":
            for c, (y, v) in enumerate(zip(values, rates)):
                k.strips.ext[c, 0], k.strips.ext[c, 1] = y, v
            return
        f0 = k.f0
        f0[:] = self.base
        for c, force in enumerate(values):
            k.strips.ext[c, 0], k.strips.ext[c, 1] = OUT_OF_REACH, 0.0
            _, (n, _), dofs, _ = self._element(self.x0[c] + self.speed * t)
            for d, shape in zip(dofs, n):
                f0[d] += force * shape

    def step(self, n: int, values: list[float], rates: list[float]) -> str:
        """t_n-1 -> t_n with the rig's input at t_n; '' or why the step failed."""
        self.apply(n * self.h, values, rates)
        status, _, solves = self.run_steps(n, 1, self.k, self.rec)
        self.iterations += solves
        return "" if status == step.OK else failure(status)

    def wire(self, t: float) -> list[tuple[float, float, float]]:
        """(height m, total rate d/dt of the wire under the moving strip m/s, slope) under each strip."""
        q, v = self.k.state.q, self.k.state.v
        out = []
        for x0 in self.x0:
            e, (n, dn), (d0, d1, d2, d3), dx = self._element(x0 + self.speed * t)
            r0, r1, r2, r3 = self._ref[e]
            y0, y1, y2, y3 = r0 + q[d0], r1 + q[d1], r2 + q[d2], r3 + q[d3]
            y = n[0] * y0 + n[1] * y1 + n[2] * y2 + n[3] * y3
            slope = (dn[0] * y0 + dn[1] * y1 + dn[2] * y2 + dn[3] * y3) / dx
            vw = n[0] * v[d0] + n[1] * v[d1] + n[2] * v[d2] + n[3] * v[d3]
            out.append((float(y), float(vw + self.speed * slope), float(slope)))
        return out

    def contact_forces(self) -> list[float]:
        """The kernel's contact force per strip at the last step (a displacement-driven rig's force)."""
        return [float(f) for f in self.k.contacts.force]

    def uplift(self) -> np.ndarray:
        """The contact wire's rise at the supports above its static height now (m)."""
        m = self.model
        return self.k.state.q[m.uplift_dofs] + m.reference[m.uplift_dofs] - m.support_y_static

    def snapshot(self) -> list[np.ndarray]:
        """A copy of every array the step changes (for a dry run before the loop)."""
        return [a.copy() for a in _arrays(self.k)]

    def restore(self, saved: list[np.ndarray]) -> None:
        for a, b in zip(_arrays(self.k), saved):
            np.copyto(a, b)
        self.iterations = 0


def _arrays(record) -> Iterator[np.ndarray]:
    """The arrays of a (nested) named record, in field order."""
    for value in record:
        if isinstance(value, np.ndarray):
            yield value
        elif isinstance(value, tuple):
            yield from _arrays(value)
