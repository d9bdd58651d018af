"""The first fast run after an install compiles numba's step for minutes under load: it must say so,
and only then. The cache is asked where numba itself looks (``case.kernel_cached``), checked here in
fresh interpreters with their own numba cache folder (``NUMBA_CACHE_DIR``)."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
MESSAGE = "compiling the fast solver's step"

# the records of a short EN 50318 fast run, and whether numba has its step without compiling
_ASK = """
from dataclasses import replace
from pantocat.config.simulation import load_simulation
from pantocat.config.registry import KINDS
from pantocat.solver.fast import case, records
from pantocat.solver.fast.catenary import cached_linear_line
from pantocat.solver.fast.model import LinearModel
import numba
cfg = load_simulation(KINDS["study"] / "en50318-300kmh-fast.yaml")
model = LinearModel(cfg, cached_linear_line(cfg))
strips = [case.StripOnWire(idx[0], ref, p.start + s.x_offset)
          for p, idx, ref in model.pantographs for s in p.model.strips]
integ, k = case.prepared_kernel(cfg, model, strips)
rec = records.records(0, len(k.strips.dof), len(k.uplift_dofs))
print("CACHED", case.kernel_cached(tuple(numba.typeof(a) for a in (1, 0, k, rec))))
"""


# the same question on the tiny records of a run's types (solver/fast/precompile.py; test_precompile
# holds them to a real run's): asked without building a model, so nothing is compiled on the way
_ASK_EXAMPLE = """
import numba
from pantocat.solver.fast import case, records
from pantocat.solver.fast.precompile import example_kernel
k = example_kernel()
rec = records.records(0, len(k.strips.dof), len(k.uplift_dofs))
print("CACHED", case.kernel_cached(tuple(numba.typeof(a) for a in (1, 0, k, rec))))
"""


def _env(cache: Path, tmp: Path) -> dict:
    return {**os.environ, "PYTHONPATH": str(ROOT), "NUMBA_CACHE_DIR": str(cache), "MPLBACKEND": "Agg",
            "PANTOCAT_CACHE": os.environ.get("PANTOCAT_CACHE", str(tmp / "pc")), "EXUDYN_SUPPRESS_UI_WINDOW_OPEN": "1"}


def test_an_empty_numba_cache_is_seen_as_not_compiled(tmp_path):
    p = subprocess.run([sys.executable, "-c", _ASK_EXAMPLE], capture_output=True, text=True, cwd=tmp_path,
                       env=_env(tmp_path / "numba", tmp_path), timeout=600)
    assert p.returncode == 0, p.stderr
    assert "CACHED False" in p.stdout


@pytest.mark.extended
def test_the_first_run_says_it_compiles_and_the_second_does_not(tmp_path):
    """A real compile (~25 s idle, minutes under load), then the same run from the warm cache."""
    env = _env(tmp_path / "numba", tmp_path)
    cmd = [sys.executable, "-m", "pantocat", "run", "en50318-300kmh-fast", "--statistics-only", "--out"]
    first = subprocess.run(cmd + [str(tmp_path / "a")], capture_output=True, text=True, env=env, timeout=1800)
    assert first.returncode == 0, first.stderr
    assert MESSAGE in first.stderr and "compiled in" in first.stderr
    second = subprocess.run(cmd + [str(tmp_path / "b")], capture_output=True, text=True, env=env, timeout=1800)
    assert second.returncode == 0, second.stderr
    assert MESSAGE not in second.stderr
    ask = subprocess.run([sys.executable, "-c", _ASK], capture_output=True, text=True, cwd=tmp_path, env=env,
                         timeout=600)
    assert "CACHED True" in ask.stdout, ask.stderr
    example = subprocess.run([sys.executable, "-c", _ASK_EXAMPLE], capture_output=True, text=True, cwd=tmp_path,
                             env=env, timeout=600)
    assert "CACHED True" in example.stdout, example.stderr


def test_a_second_process_waits_for_the_compile_in_progress_then_goes_on(tmp_path):
    """Two processes starting on a fresh install (a study's workers) compile once: while one holds
    the compile lock, the other says it waits and goes on only when the lock is released."""
    from pantocat.solver.fast.case import compile_lock

    env = _env(tmp_path / "numba", tmp_path)
    code = "from pantocat.solver.fast.case import compile_lock\nwith compile_lock():\n    print('IN', flush=True)\n"
    with _locked_env(env), compile_lock():
        other = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                 text=True, env=env)
        assert "waiting for another process compiling" in other.stderr.readline()
        assert other.poll() is None   # still waiting while the lock is held
    out, _ = other.communicate(timeout=60)
    assert other.returncode == 0 and out.split()[-1] == "IN"


class _locked_env:
    """This process's NUMBA_CACHE_DIR set as the other process's while the lock is taken (the lock
    is per install and numba cache folder)."""

    def __init__(self, env: dict):
        self.value = env["NUMBA_CACHE_DIR"]

    def __enter__(self):
        self.saved = os.environ.get("NUMBA_CACHE_DIR")
        os.environ["NUMBA_CACHE_DIR"] = self.value

    def __exit__(self, *exc):
        if self.saved is None:
            os.environ.pop("NUMBA_CACHE_DIR", None)
        else:
            os.environ["NUMBA_CACHE_DIR"] = self.saved
