"""Several fast-solver cases stepped together in one process (``run_batch``): cases whose Newton
matrix S = M + gamma' D + beta' K and K, D are the same (same catenary, mesh, time step,
integrator, and the same lumped chains: their masses, links and dampers are coordinates of the
model) step in lock-step, each with its own state, contacts, Newton loop and low-rank corrections.
What they share runs once for all: the K q* + D v* products read the half bands once for every
case, and the first back-substitution of each step solves every case's right-hand side at once
(``fast_kernel.solve_many``: the per-row coefficients loaded once, the k independent recurrences
overlapping in the pipeline that one latency-bound recurrence leaves idle). A case that needs a
further Newton iteration solves it alone.

What may differ within a batch: the speed (the strips' paths, the aerodynamic force, the static
deflection of the chain, the Newton tolerance's scale), the static uplift, the contact law, the
pantographs' start positions and the duration; each case's forces, heights and iterations are
those of its own ``fast.run`` (tests/solver/test_fast_batch.py: to round-off). Cases whose
matrices differ are stepped in separate groups, so a batch is always correct; ``batch_key`` is
what a study groups by so that groups are whole.
"""
from __future__ import annotations

import hashlib
import math
import time as _time

import numpy as np

from ..catenary.static_cache import static_key
from ..config.simulation import SimulationConfig
from ..errors import SolverError
from ..pantograph.lumped import chain_links
from .fast import KernelData, case_result, divergence_error, prepare_case
from .result import RunResult
from .scaffold import RunScaffold


def batch_key(cfg: SimulationConfig) -> tuple | None:
    """What the iteration matrix depends on, for grouping a study's cases (None: the case runs
    alone: not the fast solver, a held mean force: several runs of changing uplift)."""
    if cfg.solver.mode != "fast" or cfg.dimensions != 2 or any(p.mean_force is not None for p in cfg.pantographs):
        return None
    s = cfg.solver
    chains = tuple((repr(tuple(m.mass for m in p.model.masses)), repr(chain_links(p.model))) for p in cfg.pantographs)
    return (static_key(cfg.catenary, s.element_length)[0], s.element_length, s.time_step, s.integrator,
            s.spectral_radius, chains)


def _matrix_digest(k: KernelData) -> str:
    h = hashlib.sha256()
    for a in k.band:
        h.update(np.ascontiguousarray(a).tobytes())
        h.update(repr(a.shape).encode())
    return h.hexdigest()


def run_batch(cfgs: list[SimulationConfig], scaffolds: list[RunScaffold] | None = None) -> list[RunResult | SolverError]:
    """Each configuration's ``fast.run`` result (or its divergence error), the cases with the same
    matrices stepped together (module docstring)."""
    scaffolds = scaffolds or [RunScaffold(cfg) for cfg in cfgs]
    setups = [prepare_case(cfg, sc, None) for cfg, sc in zip(cfgs, scaffolds)]
    kernels = [KernelData(su.integrator, su.model, su.contacts) for su in setups]
    groups: dict[str, list[int]] = {}
    for i, k in enumerate(kernels):
        groups.setdefault(_matrix_digest(k), []).append(i)
    out: list = [None] * len(cfgs)
    for members in groups.values():
        for i, res in zip(members, _step_together([setups[i] for i in members], [kernels[i] for i in members])):
            out[i] = res
    return out


def shared_arrays(kernels: list[KernelData]) -> tuple:
    """The arrays the batched products and solve work on: each case's padded q*, v* and c become
    rows of one array (its kernel tuples rebound to views of them); the first right-hand sides are
    copied into the columns of X for the solve and back."""
    from numba.typed import List

    k0 = kernels[0]
    N = k0.vec[0].shape[0]
    pad = (k0.vec[7].shape[0] - N) // 2
    QP, VP = np.zeros((len(kernels), N + 2 * pad)), np.zeros((len(kernels), N + 2 * pad))
    C, X, Z = np.zeros((len(kernels), N)), np.zeros((N + 16, len(kernels))), np.zeros((N + 16, len(kernels)))  # solve_many: lanes
    for c, k in enumerate(kernels):
        v = k.vec
        k.vec = (v[0], v[1], v[2], v[3], QP[c, pad:pad + N], VP[c, pad:pad + N], v[6], QP[c], VP[c])
        w = k.work
        k.work = (w[0], w[1], w[2], w[3], C[c])
    return (QP, VP, C, X, Z), List


def _step_together(setups: list, kernels: list[KernelData]) -> list[RunResult | SolverError]:
    from . import fast_kernel as fk

    t0 = _time.perf_counter()
    shared, List = shared_arrays(kernels)
    recs = [tuple(np.empty((su.steps, n)) for n in (len(su.contacts), len(su.contacts), len(k.up_dofs)))
            for su, k in zip(setups, kernels)]
    cases = List()
    for k, rec in zip(kernels, recs):
        cases.append((k.p, k.vec, k.f0, k.ct, k.cw, k.cs, k.dr, k.ds, k.st, k.up_dofs, k.work, rec))
    n = len(setups)
    last = np.array([su.steps for su in setups], dtype=np.int64)
    status, done, solves = np.zeros(n, np.int64), np.zeros(n, np.int64), np.zeros(n, np.int64)
    band = kernels[0].band
    fk.run_batch_steps(1, 0, band, cases, last, status, done, solves, shared)  # load the machine code
    t_load = _time.perf_counter() - t0
    every = [su.frames.every for su in setups if su.frames is not None]
    chunk = math.gcd(*every, setups[0].scaffold.every) if every else max(setups[0].scaffold.every, 50)
    h = setups[0].cfg.solver.time_step
    t0 = _time.perf_counter()
    first = 1
    while first <= last.max() and np.any((status == fk.OK) & (done < last)):
        fk.run_batch_steps(first, chunk, band, cases, last, status, done, solves, shared)
        end = first + chunk - 1
        for su, k, d in zip(setups, kernels, done):
            if su.frames is not None and d == end and d % su.frames.every == 0:
                su.frames.add(d * h, k.vec[0])
            if d == end:
                su.scaffold.report(d - d % su.scaffold.every, d * h)
        first += chunk
    t_dyn = _time.perf_counter() - t0
    total = float(last.sum())
    out: list = []
    for c, (su, k) in enumerate(zip(setups, kernels)):
        su.integrator.iterations += int(solves[c])
        su.integrator.q = k.vec[0]
        if status[c] != fk.OK:
            why = "Newton did not converge in 12 iterations" if status[c] == fk.NEWTON_FAILED else \
                "the solution is no longer finite"
            out.append(divergence_error(su.cfg, (done[c] + 1) * h, why))
            continue
        # the batch's time shared out by steps: a case's own cost, summed over the batch = its wall
        su.wall.update(kernel_load=t_load * su.steps / total, dynamics=t_dyn * su.steps / total)
        res = case_result(su, *recs[c], "compiled")
        res.info["batch"] = {"cases": n, "dynamics_s": t_dyn}
        out.append(res)
    return out
