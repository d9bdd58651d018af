"""The bad-input corpus (tests/data/bad/): one broken catenary, pantograph (rigid, pneumatic,
multibody, flexible), simulation, sweep or optimisation file per problem. Each file's header says
what is wrong (``# problem:``), the key the message must name (``# expect:``, as the message prints
it, e.g. ``masses[head].mass``; the message may name a key under it, ``spans.length.value``), the
command that reads it (``# command:``) and, where the problem sits in another file than the one
given, that file (``# names:``). Every one is refused with exit code 2, one message naming file
and key, no traceback, nothing written, in 10 s.

They run in this process (``pantocat.cli.main``), so the corpus costs seconds; one runs through a
subprocess as a user would."""
from __future__ import annotations

import os
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest

from pantocat import cli
from tests.conftest import ROOT

BAD = ROOT / "tests" / "data" / "bad"
TIME_LIMIT_S = 10.0
ARGS = {"run": [], "static": [], "frf": [], "modes": [], "sweep": ["--workers", "0"], "optimise": ["--workers", "0"],
        "validate cosim": []}


def header(path: Path) -> dict[str, str]:
    """The ``# key: value`` lines at the top of a corpus file."""
    out = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        if not line.startswith("# ") or ":" not in line:
            break
        k, v = line[2:].split(":", 1)
        out[k.strip()] = v.strip()
    return out


FILES = sorted(BAD.glob("*.yaml"))
# the file (a variant says whose), then the key or a key under it (``spans.length.value``, ``joints[knee].bodies[1]``)
KEY = r"{file}(?: \(a variant of [^)]*\))?: {key}[.:\[]"


def test_the_corpus_covers_every_kind_of_file_and_is_large_enough():
    kinds = {f.name.split("-")[0] + ("-" + f.name.split("-")[1] if f.name.startswith("pantograph-") else "")
             for f in FILES}
    assert len(FILES) >= 40
    assert {"catenary", "simulation", "sweep", "optimisation", "pantograph-rigid", "pantograph-pneumatic",
            "pantograph-multibody", "pantograph-flexible"} <= kinds
    for f in FILES:
        h = header(f)
        assert h.get("problem") and h.get("expect") and h.get("command") in ARGS, f.name


@pytest.mark.parametrize("path", FILES, ids=[f.stem for f in FILES])
def test_a_broken_file_is_refused_naming_file_and_key(path, tmp_path, capsys):
    h = header(path)
    out = tmp_path / "out"
    t0 = time.perf_counter()
    rc = cli.main([*h["command"].split(), str(path), "--out", str(out), *ARGS[h["command"]]])
    took = time.perf_counter() - t0
    err = capsys.readouterr().err
    named = h.get("names", path.name)
    assert rc == 2, err
    assert re.search(KEY.format(file=re.escape(named), key=re.escape(h["expect"])), err), err
    assert "Traceback" not in err and err.count("pantocat: error:") == 1
    assert not out.exists()
    assert took < TIME_LIMIT_S, f"{took:.1f} s"


def test_one_broken_file_through_the_command_line(tmp_path):
    path = BAD / "simulation-speed-above-wave-speed.yaml"
    env = {**os.environ, "PYTHONPATH": str(ROOT), "EXUDYN_SUPPRESS_UI_WINDOW_OPEN": "1", "MPLBACKEND": "Agg"}
    r = subprocess.run([sys.executable, "-m", "pantocat", "run", str(path), "--out", str(tmp_path / "o")],
                       env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and f"{path.name}: speed:" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "o").exists()
