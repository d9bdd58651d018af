"""Studies on the Dask engine: a study killed with kill -9 resumes without repeating or losing a
finished case; a worker that dies is survived (its case re-run on a new worker)."""
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from pantocat.studies.engine import Engine
from tests.conftest import MODELS, ROOT


def crash_once(marker: str) -> int:
    """The first call kills its own worker process; the re-run returns the worker's pid."""
    if not os.path.exists(marker):
        Path(marker).write_text("crashed")
        os.kill(os.getpid(), signal.SIGKILL)
    return os.getpid()


def test_a_worker_that_dies_is_survived_and_its_case_rerun(tmp_path):
    marker = tmp_path / "crashed"
    with Engine(n_workers=1) as engine:
        pid = engine.map(crash_once, [(str(marker),)])[0]
    assert marker.read_text() == "crashed" and pid != os.getpid()


@pytest.mark.extended
def test_a_study_killed_with_kill_9_resumes_without_repeating_or_losing_a_case(tmp_path):
    sim = {"name": "tiny", "catenary": str(MODELS / "catenaries" / "tram-trolley-30m.yaml"),
           "pantographs": [{"name": "p", "model": str(MODELS / "pantographs" / "benchmark-3mass-two-strips-pneumatic.yaml"),
                            "start": "40 m"}],
           "speed": "60 km/h", "distance": "10 m", "analysis": {"section": ["41 m", "49 m"]},
           "outputs": {"solution_file": False}}
    (tmp_path / "sim.yaml").write_text(yaml.safe_dump(sim))
    masses = [f"{m} kg" for m in (5, 6, 7, 8, 9, 10)]
    (tmp_path / "study.yaml").write_text(yaml.safe_dump({
        "name": "kill", "simulation": "sim.yaml", "grid": [{"path": "pantograph.masses.head.mass", "values": masses}]}))
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "pantocat", "sweep", str(tmp_path / "study.yaml"), "--out", str(out), "--workers", "2"]
    env = {**os.environ, "EXUDYN_SUPPRESS_UI_WINDOW_OPEN": "1", "MPLBACKEND": "Agg",
           "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen(cmd, cwd=tmp_path, env=env, start_new_session=True, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline and not list(out.glob("*/summary.json")):
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    time.sleep(1.0)  # let any orphan finish its write (it may only add finished cases)
    finished = {p.parent.name: p.stat().st_mtime_ns for p in out.glob("*/summary.json")}
    assert finished and len(finished) < len(masses), finished
    assert not (out / "sweep.json").exists()
    rerun = subprocess.run(cmd, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)
    assert rerun.returncode == 0, rerun.stderr[-3000:]
    result = json.loads((out / "sweep.json").read_text())
    assert len(result["cases"]) == len(masses)
    for c in result["cases"]:
        assert (out / c["folder"] / "summary.json").exists()
        if c["folder"] in finished:  # finished before the kill: read back, not run again
            assert c["resumed"]
            assert (out / c["folder"] / "summary.json").stat().st_mtime_ns == finished[c["folder"]]
    assert sum(not c["resumed"] for c in result["cases"]) == len(masses) - len(finished)
