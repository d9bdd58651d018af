"""The fast solver's step is compiled ahead of its first run (``solver/fast/precompile.py``, run by
hand or by a packager) against tiny records: they must have the very types of a real run's records,
or the cache it fills is never hit and the first run compiles after all."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

from pantocat.config.registry import KINDS
from pantocat.config.simulation import load_simulation
from pantocat.solver.fast import case, precompile, records
from pantocat.solver.fast.integrator import Integrator

ROOT = Path(__file__).resolve().parents[2]


def _real_signatures(study: str) -> dict:
    """The argument types of a real run's calls, from its records (not stepped, nothing compiled)."""
    cfg = load_simulation(KINDS["study"] / study)
    model = case.line_model(cfg, None)
    strips = []
    for p, idx, ref in model.pantographs:
        heads = model.heads(p) if cfg.dimensions == 3 else [None] * len(p.model.strips)
        for s, head in zip(p.model.strips, heads):
            strips.append(case.StripOnWire(idx[0], ref, p.start + s.x_offset, head,
                                           p.lateral if cfg.dimensions == 3 else None))
    k = records.kernel(Integrator(cfg, model), model, strips)
    return precompile.signatures(precompile.example_args(k))


def test_the_precompiled_types_are_a_planar_runs():
    real, example = _real_signatures("en50318-300kmh-fast.yaml"), precompile.signatures(precompile.example_args())
    assert [f.py_func.__name__ for f in real] == ["run_steps", "place", "nonlinear", "banded_cholesky"]
    for f in real:
        assert real[f] == example[f], f.py_func.__name__


@pytest.mark.extended
def test_the_precompiled_types_are_a_3d_runs():
    real, example = _real_signatures("en50318-300kmh-3d-fast.yaml"), precompile.signatures(precompile.example_args())
    for f in real:
        assert real[f] == example[f], f.py_func.__name__


@pytest.mark.extended
def test_after_the_precompile_the_first_run_does_not_compile(tmp_path):
    """The build's step (``python -m pantocat.solver.fast.precompile``) into an empty numba cache,
    then a first run on that cache: it must find its step there (no compile message)."""
    env = {**os.environ, "PYTHONPATH": str(ROOT), "NUMBA_CACHE_DIR": str(tmp_path / "numba"), "MPLBACKEND": "Agg",
           "PANTOCAT_CACHE": os.environ.get("PANTOCAT_CACHE", str(tmp_path / "pc")),
           "EXUDYN_SUPPRESS_UI_WINDOW_OPEN": "1"}
    pre = subprocess.run([sys.executable, "-m", "pantocat.solver.fast.precompile"], capture_output=True, text=True,
                         env=env, timeout=1800)
    assert pre.returncode == 0, pre.stderr
    run = subprocess.run([sys.executable, "-m", "pantocat", "run", "en50318-300kmh-fast", "--statistics-only",
                          "--out", str(tmp_path / "a")], capture_output=True, text=True, env=env, timeout=1800)
    assert run.returncode == 0, run.stderr
    assert "compiling the fast solver's step" not in run.stderr
