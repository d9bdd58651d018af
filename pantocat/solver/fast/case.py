"""The fast solver's case driver (``solver: {mode: fast}``; ``run`` is what the solver registry
calls): the model of one simulation, its strips, the integrator at the start state, the compiled
steps a progress period (or an output write period) per call, and the ``RunResult``."""
from __future__ import annotations

import hashlib
import os
import sys
import tempfile
import time as _time
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterator

import numba
import numpy as np
from numba.core.caching import FunctionCache

from ...catenary.linear_line import LinearLine, linear_line
from ...catenary.statics import StaticSolution
from ...config.simulation import SimulationConfig
from ...config.three_d import LateralInput
from ...pantograph.head3d import HeadProfile
from ..drawing import describe_linear
from ..monolithic import StripSeries3D
from ..result import RunResult, StripSeries
from ..scaffold import RunScaffold, divergence_error
from . import records, step
from .catenary import cached_linear_line
from .integrator import Integrator, start
from .model import LinearModel
from .model3d import LineModel3D


@dataclass(frozen=True)
class StripOnWire:
    """A strip on the contact wire: its coordinate in the model (-1: moved from outside, as the
    co-simulation's Exudyn pantographs are), its reference height (m), where it starts (m); in 3D
    its head across the track and its pantograph's centre line."""

    dof: int
    reference: float
    x0: float
    head: HeadProfile | None = None
    lateral: LateralInput | None = None


def line_model(cfg: SimulationConfig, static: StaticSolution | LinearLine | None, chains: bool = True) -> LinearModel:
    """The model of a run in its dimensions on the linear line (planar, or linearised about the 3D
    statics), from the cache when ``static`` is None."""
    line = static if isinstance(static, LinearLine) else \
        linear_line(static) if isinstance(static, StaticSolution) else cached_linear_line(cfg)
    return LineModel3D(cfg, line, chains) if cfg.dimensions == 3 else LinearModel(cfg, line, chains)


def prepared_kernel(cfg: SimulationConfig, model: LinearModel, strips: list[StripOnWire]
                    ) -> tuple[Integrator, records.Kernel]:
    """The integrator and the compiled step's records at the start state."""
    integ = Integrator(cfg, model)
    k = records.kernel(integ, model, strips)
    start(k, model)
    return integ, k


def load_kernel(k: records.Kernel) -> Callable:
    """``step.run_steps`` for these records, its machine code loaded (numba's on-disk cache; compiled
    on the first run after an install) by a call of no steps, so that the dynamics' time is the
    steps' alone. Returned as the compiled function itself: numba's per-call type dispatch costs
    ~40 us more on named records than on plain tuples (measured 65-85 against 25-41 us), every
    call, and the co-simulation calls once per step."""
    rec = records.records(0, len(k.strips.dof), len(k.uplift_dofs))
    sig = tuple(numba.typeof(a) for a in (1, 0, k, rec))
    if kernel_cached(sig) is False:
        with compile_lock():  # one compile per install: processes starting together wait, then load it
            if kernel_cached(sig) is False:  # the one wait a new user meets: said, not silent
                print("pantocat: compiling the fast solver's step (numba, once after an install or an update; "
                      "~25 s on an idle machine, longer under load) ...", file=sys.stderr, flush=True)
                t0 = _time.perf_counter()
                step.run_steps(1, 0, k, rec)
                print(f"pantocat: compiled in {_time.perf_counter() - t0:.0f} s, cached for the next runs",
                      file=sys.stderr, flush=True)
    step.run_steps(1, 0, k, rec)
    return step.run_steps.get_overload(sig)


@contextmanager
def compile_lock() -> Iterator[None]:
    """Held while this process compiles the step: an exclusive lock on a file named after this
    install's step.py (in the temporary folder), so that the workers of a study, or a second run,
    started on a fresh install wait for one compile instead of each compiling (minutes of CPU each
    on a loaded machine). Where file locks are unavailable, no lock."""
    try:
        import fcntl
    except ImportError:  # not POSIX
        yield
        return
    where = f"{Path(step.__file__).resolve()}|{os.environ.get('NUMBA_CACHE_DIR', '')}"  # numba's cache this compile fills
    name = hashlib.sha256(where.encode()).hexdigest()[:16]
    with open(Path(tempfile.gettempdir()) / f"pantocat-compile-{name}.lock", "a") as f:
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            print("pantocat: waiting for another process compiling the fast solver's step ...", file=sys.stderr,
                  flush=True)
            fcntl.flock(f, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(f, fcntl.LOCK_UN)


def kernel_cached(sig: tuple) -> bool | None:
    """Whether ``step.run_steps`` for these argument types is compiled in this process or in numba's
    on-disk cache; from the cache it is loaded into the dispatcher here, as numba's own first call
    would (the same ``FunctionCache``, its key and source stamp checked), so nothing is loaded
    twice. None when numba's cache does not answer as expected: then nothing is said."""
    disp = step.run_steps
    try:
        if tuple(sig) in disp.overloads:
            return True
        compiled = FunctionCache(disp.py_func).load_overload(tuple(sig), disp.targetctx)
        if compiled is None:
            return False
        if not compiled.objectmode:  # what numba's dispatcher does with a cache hit
            disp.targetctx.insert_user_function(compiled.entry_point, compiled.fndesc, [compiled.library])
        disp.add_overload(compiled)
        return True
    except Exception:  # noqa: BLE001 - a change of numba's cache: say nothing rather than something wrong
        return None


def failure(status: int) -> str:
    """Why the compiled step stopped."""
    return "Newton did not converge in 12 iterations" if status == step.NEWTON_FAILED else \
        "the solution is no longer finite"


class _Frames:
    """The drawn coordinates every output write period, for pictures (the fast solver writes no
    Exudyn solution file)."""

    def __init__(self, cfg: SimulationConfig, drawn: np.ndarray, q0: np.ndarray):
        self.every = max(1, int(round(cfg.output.write_period / cfg.solver.time_step)))
        self.drawn = drawn
        self.t, self.q = [0.0], [q0[drawn]]

    def add(self, t: float, q: np.ndarray) -> None:
        self.t.append(t)
        self.q.append(q[self.drawn])

    def record(self) -> dict:
        return {"time": np.array(self.t), "coordinates": np.array(self.q)}


def step_all(integ: Integrator, k: records.Kernel, run_steps: Callable, steps: int, scaffold: RunScaffold,
             frames: _Frames | None = None) -> records.Records:
    """Every step in the compiled kernel (``run_steps``: ``load_kernel``'s), a progress period (or an
    output write period, when frames are drawn) per call; raises the divergence report if a step fails."""
    rec = records.records(steps, len(k.strips.dof), len(k.uplift_dofs))
    chunk = frames.every if frames is not None else max(scaffold.every, 50)
    done = 0
    while done < steps:
        n = min(chunk, steps - done)
        part = records.Records(*(a[done:done + n] for a in rec))
        status, ok, solves = run_steps(done + 1, n, k, part)
        integ.iterations += solves
        if status != step.OK:
            raise divergence_error(integ.cfg, (done + ok + 1) * integ.h, failure(status))
        done += n
        if frames is not None and done % frames.every == 0:
            frames.add(done * integ.h, k.state.q)
        scaffold.report(done - done % scaffold.every, done * integ.h)
    return rec


def run(cfg: SimulationConfig, scaffold: RunScaffold, static: StaticSolution | LinearLine | None = None
        ) -> RunResult:
    """Run one simulation with the fast solver (no Exudyn solution file: with ``output:
    solution_file`` on, the node heights are recorded every write period for pictures instead)."""
    t0 = _time.perf_counter()
    model = line_model(cfg, static)
    t1 = _time.perf_counter()
    strips, series = [], []
    for p, idx, strip_ref in model.pantographs:
        heads = model.heads(p) if cfg.dimensions == 3 else [None] * len(p.model.strips)
        for s, head in zip(p.model.strips, heads):
            strips.append(StripOnWire(idx[0], strip_ref, p.start + s.x_offset, head,
                                      p.lateral if cfg.dimensions == 3 else None))
            series.append((p.name, s, head))
    integ, k = prepared_kernel(cfg, model, strips)
    t2 = _time.perf_counter()
    run_steps = load_kernel(k)
    wall = {"static": t1 - t0, "build": t2 - t1, "kernel_load": _time.perf_counter() - t2}
    q = k.state.q
    first = (k.contacts.force[None].copy(), np.array([[s.reference + q[s.dof] for s in strips]]),
             q[model.uplift_dofs][None], np.column_stack([k.contacts.u, k.contacts.zone, k.contacts.lateral_force])[None])
    steps = int(round(cfg.duration / cfg.solver.time_step))
    # pictures of the node heights: planar only (a 3D frame would need the lateral field drawn too)
    pictures = cfg.output.solution_file and cfg.output.files != "statistics" and cfg.dimensions == 2
    drawing, drawn = describe_linear(cfg, model) if pictures else (None, None)
    frames = _Frames(cfg, drawn, q) if drawing else None
    t0 = _time.perf_counter()
    rec = step_all(integ, k, run_steps, steps, scaffold, frames)
    wall["dynamics"] = _time.perf_counter() - t0
    if drawing:
        drawing["frames"] = frames.record()
    forces, heights, uplift, lateral = (np.concatenate([a, b]) for a, b in zip(first, rec))
    up = uplift + model.reference[model.uplift_dofs][None, :] - model.support_y_static[None, :]
    out = [_series(name, s, head, forces[:, j], heights[:, j], lateral[:, j]) for j, (name, s, head) in enumerate(series)]
    info = {"coordinates": model.size, "bandwidth": integ.lu.bandwidth, "kernel": "compiled"}
    if cfg.dimensions == 3:
        info["dimensions"] = 3
    return scaffold.result(np.arange(steps + 1) * cfg.solver.time_step, out, up, wall, steps, integ.iterations, {},
                           info, drawing=drawing)


def _series(pantograph: str, strip, head: HeadProfile | None, force: np.ndarray, height: np.ndarray,
            lateral: np.ndarray) -> StripSeries:
    """A strip's record; in 3D with where the wire ran on its head (u, zone, lateral force)."""
    if head is None:
        return StripSeries(pantograph, strip.name, strip.x_offset, force, height)
    return StripSeries3D(pantograph, strip.name, strip.x_offset, force, height, lateral=lateral[:, 0].copy(),
                         zone=lateral[:, 1].astype(int), lateral_force=lateral[:, 2].copy(), head=head)
