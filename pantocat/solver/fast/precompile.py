"""The fast solver's compiled step, built ahead of its first run: numba compiles the functions Python
calls (``step.run_steps``, and ``elements.place``, ``elements.nonlinear``,
``banded.banded_cholesky`` of the start) for the argument types every run passes, into numba's
on-disk cache (``__pycache__`` beside the sources, or ``NUMBA_CACHE_DIR``), without any model:
from tiny records of the same types (``example_args``; ``tests/solver/test_precompile.py`` holds
them to the records of real planar and 3D runs).

Run by hand, ``python -m pantocat.solver.fast.precompile``, or by a packager building a wheel
without build isolation (the wheel then carries the cache; numba keys it by its own version, the
CPU and a hash of each source file, so a wheel built on another CPU falls back to the first run's
compile). Not run by ``pip install .``: pip's isolated build environment cannot import pantocat.
"""
from __future__ import annotations

import sys
import time

import numba
import numpy as np

from . import records
from .banded import KD_FIXED, NO_LANES, Band, banded_cholesky
from .elements import nonlinear, place
from .step import run_steps


def _f(*shape) -> np.ndarray:
    return np.zeros(shape)


def _i(*shape) -> np.ndarray:
    return np.zeros(shape, dtype=np.int64)


def example_kernel(n: int = 4 * KD_FIXED) -> records.Kernel:
    """A ``records.Kernel`` of ``n`` coordinates, one strip, two wire elements and one dropper: the
    types ``records.kernel`` gives a real run (values meaningless: compiled against, never stepped)."""
    kd = KD_FIXED
    qp, vp = _f(n + 2 * kd), _f(n + 2 * kd)
    state = records.State(_f(n), _f(n), _f(n), _f(n), qp[kd:kd + n], vp[kd:kd + n], _f(n), qp, vp)
    params = records.Params(*[0.0] * 14)  # h, the 9 update constants, tol, the contact law's k, e, c
    band = Band(_f(n + kd, kd + 1), _f(n), _f(2 * (kd + 1), n + kd), _f(0, 0), NO_LANES)
    strips = records.Strips(_i(1), _f(1), 0.0, _f(1), _f(1), _f(1, 2), _f(1, 4), _f(1, 3))
    wire = records.Wire(_f(3), _f(2), _i(2, 4), _f(2, 4), _i(2, 0), _f(2, 0))
    contacts = records.Contacts(_i(1, 5), _f(1, 5, n), _i(1), _f(1, 5), _f(1), _i(1, 5, 2), _f(1), _f(1), _i(1, 5),
                                _i(1, 0), _f(1, 0), _f(1), _f(1, 2), _f(1), _i(1), _f(1))
    droppers = records.Droppers(_i(1, 1), _i(1, 1), _f(1), _f(1), _f(1), _f(1, 1))
    dropper_state = records.DropperState(np.zeros(1, dtype=np.bool_), np.zeros(1, dtype=np.bool_), _f(1, n),
                                         _i(1, 2))
    stops = records.Stops(_i(0), _i(0), _f(0), _f(0), _f(0))
    return records.Kernel(params, state, band, _f(n), strips, wire, contacts, droppers, dropper_state, stops,
                          _i(1), records.Work(*(_f(n) for _ in range(5)), _f(0), _f(0)))


def example_args(k: records.Kernel | None = None) -> dict:
    """Per function Python calls, its arguments as the run passes them (``case.load_kernel``,
    ``integrator.start``, ``integrator.BandedCholesky``)."""
    k = example_kernel() if k is None else k
    s, n = k.state, k.state.q.shape[0]
    return {
        run_steps: (1, 0, k, records.records(0, k.strips.dof.shape[0], k.uplift_dofs.shape[0])),
        place: (0.0, k.strips, k.wire, k.contacts, k.band.rows, k.band.inv2),
        nonlinear: (k.params, s.q, s.v, np.zeros(n), k.strips, k.contacts, k.droppers, k.dropper_state, k.stops,
                    np.zeros(n)),
        banded_cholesky: (np.zeros((KD_FIXED + 2, n)),),
    }


def signatures(args: dict) -> dict:
    """numba's argument types of each call."""
    return {f: tuple(numba.typeof(a) for a in a_) for f, a_ in args.items()}


def compile_kernels() -> list[tuple[str, float]]:
    """Compile (or load from numba's cache) every function Python calls for the example types; with
    ``cache=True`` numba writes each to its cache. Returns (name, seconds) per function."""
    done = []
    for f, sig in signatures(example_args()).items():
        t0 = time.perf_counter()
        f.compile(sig)
        done.append((f.py_func.__name__, time.perf_counter() - t0))
    return done


def main() -> int:
    t0 = time.perf_counter()
    for name, s in compile_kernels():
        print(f"pantocat: {name} compiled or loaded in {s:.1f} s", file=sys.stderr)
    print(f"pantocat: the fast solver's step is in numba's cache ({time.perf_counter() - t0:.0f} s)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
