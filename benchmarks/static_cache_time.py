"""Time the EN 50318 line's static state, 3D and planar, side by side in one process: solved, then
from the cache file (as a new process would read it: the in-memory copy dropped), then from memory.

    PYTHONPATH=. python benchmarks/static_cache_time.py

Uses a fresh temporary cache folder (the solve is part of the measurement). Each figure is the
wall time and, beside it, the process's CPU time (a loaded machine inflates the first, not the
second)."""
import os
import tempfile
import time
from pathlib import Path

os.environ["PANTOCAT_CACHE"] = tempfile.mkdtemp(prefix="pantocat-static-time-")
from pantocat.catenary import static_cache  # noqa: E402  (after the cache folder is set)
from pantocat.config.simulation import load_simulation  # noqa: E402
cfg = load_simulation(Path(__file__).resolve().parent.parent / "studies" / "en50318-300kmh-3d.yaml")
n = max(sum(len(p.model.strips) for p in cfg.pantographs), 1)


CPU: dict[int, list[float]] = {2: [], 3: []}


def timed(dims: int) -> float:
    t0, c0 = time.perf_counter(), time.process_time()
    static_cache.cached_static_equilibrium(cfg.catenary, cfg.solver.element_length, n_probes=n, dimensions=dims)
    CPU[dims].append(time.process_time() - c0)
    return time.perf_counter() - t0


for dims in (3, 2):
    static_cache._LIVE.clear()
    solved = timed(dims)
    files = []
    for _ in range(5):
        static_cache._LIVE.clear()
        files.append(timed(dims))
    live = timed(dims)
    print(f"{dims}D: solved {solved:.2f} s; from the file {min(files):.3f} s (best of 5: {', '.join(f'{f:.3f}' for f in files)}); "
          f"from memory {live * 1e3:.2f} ms; solve/file {solved / min(files):.1f}x; CPU from the file: best "
          f"{min(CPU[dims][1:-1]):.3f} s, median {sorted(CPU[dims][1:-1])[2]:.3f} s; load average {os.getloadavg()[0]:.1f}")
