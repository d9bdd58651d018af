"""A real Dask cluster with faults injected: ``dask scheduler`` and ``dask worker`` started as
separate processes on 127.0.0.1, a small fast-solver sweep run against ``--scheduler``, then a
worker killed with kill -9, and (separately) the scheduler killed and started again mid-study. The
study completes, or stops with a clear message and resumes, with no case lost and none run twice:
every case's runs are logged by a ``sitecustomize`` on the workers' path (a start and an end line
per run), so a case that finished twice would show two end lines. And two ``pantocat sweep``
processes on one output folder: the second is refused (the study lock).

Every wait is bounded; every process started here is killed in ``finally``."""
from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

import pytest
import yaml

from tests.conftest import MODELS, ROOT

DASK = Path(sys.executable).with_name("dask")
CASES = 6
SITE = '''
import os, time, pantocat.studies.run as run
_real = run.run_to_folder
def _logged(cfg, out, *a, **k):
    def line(what):
        with open(os.environ["CASE_LOG"], "a") as fh:
            fh.write(f"{what} {os.path.basename(str(out))} {os.getpid()}\\n")
    line("start")
    time.sleep(float(os.environ.get("CASE_DELAY", "0")))  # long enough to be caught mid-case
    summary = _real(cfg, out, *a, **k)
    line("end")
    return summary
run.run_to_folder = _logged
_full = os.environ.get("FULL_DISK_CASE")  # this case's summary.json meets a full disk
if _full:
    import errno, pantocat.post.output as output
    def _no_space(p):
        raise OSError(errno.ENOSPC, "No space left on device")
    def _write_json(path, data, _real_write=run.write_json):
        if os.path.basename(os.path.dirname(str(path))) == _full and str(path).endswith("summary.json"):
            return output.atomic_path(path, _no_space)
        return _real_write(path, data)
    run.write_json = _write_json
'''

pytestmark = pytest.mark.skipif(not DASK.exists(), reason="the dask command is not installed beside this Python")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait(condition, timeout: float, what: str) -> None:
    deadline = time.time() + timeout
    while time.time() < deadline:
        if condition():
            return
        time.sleep(0.2)
    raise AssertionError(f"timed out after {timeout:.0f} s waiting for {what}")


class Cluster:
    """Processes of a local cluster, and the study's environment."""

    def __init__(self, tmp: Path):
        self.tmp, self.port, self.procs = tmp, _free_port(), []
        site = tmp / "site"
        site.mkdir()
        (site / "sitecustomize.py").write_text(SITE)
        self.log = tmp / "cases.log"
        self.env = {**os.environ, "PYTHONPATH": f"{site}{os.pathsep}{ROOT}", "CASE_LOG": str(self.log),
                    "EXUDYN_SUPPRESS_UI_WINDOW_OPEN": "1", "MPLBACKEND": "Agg", "CASE_DELAY": "2"}

    @property
    def address(self) -> str:
        return f"tcp://127.0.0.1:{self.port}"

    def start(self, *args: str) -> subprocess.Popen:
        p = subprocess.Popen(list(args), cwd=self.tmp, env=self.env, start_new_session=True,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.procs.append(p)
        return p

    def scheduler(self) -> subprocess.Popen:
        p = self.start(str(DASK), "scheduler", "--host", "127.0.0.1", "--port", str(self.port), "--no-dashboard")
        _wait(lambda: _listening(self.port), 60, "the scheduler")
        return p

    def worker(self) -> subprocess.Popen:
        return self.start(str(DASK), "worker", self.address, "--nthreads", "1", "--no-nanny", "--no-dashboard",
                          "--death-timeout", "60")

    def kill(self, p: subprocess.Popen) -> None:
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        p.wait(timeout=30)

    def close(self) -> None:
        for p in self.procs:
            if p.poll() is None:
                self.kill(p)

    def runs(self) -> tuple[Counter, Counter]:
        lines = self.log.read_text().split() if self.log.exists() else []
        words = [lines[i:i + 3] for i in range(0, len(lines), 3)]
        return Counter(c for w, c, _ in words if w == "start"), Counter(c for w, c, _ in words if w == "end")


def _listening(port: int) -> bool:
    with socket.socket() as s:
        return s.connect_ex(("127.0.0.1", port)) == 0


def _study(tmp: Path) -> Path:
    sim = {"name": "tiny", "catenary": str(MODELS / "catenaries" / "tram-trolley-30m.yaml"),
           "pantographs": [{"name": "p", "model": str(MODELS / "pantographs" / "benchmark-3mass.yaml"), "start": "40 m"}],
           "speed": "60 km/h", "distance": "6 m", "analysis": {"section": ["41 m", "45 m"]},
           "solver": {"mode": "fast"}, "outputs": {"files": "statistics"}}
    (tmp / "sim.yaml").write_text(yaml.safe_dump(sim))
    masses = [f"{5 + i} kg" for i in range(CASES)]
    (tmp / "study.yaml").write_text(yaml.safe_dump({
        "name": "cluster", "simulation": "sim.yaml", "grid": [{"path": "pantograph.masses.head.mass", "values": masses}]}))
    return tmp / "study.yaml"


@pytest.fixture
def cluster(tmp_path):
    c = Cluster(tmp_path)
    try:
        yield c
    finally:
        c.close()


def _sweep(cluster: Cluster, out: Path, *extra: str) -> list[str]:
    return [sys.executable, "-m", "pantocat", "sweep", str(_study(cluster.tmp)), "--out", str(out), *extra]


def _finished(out: Path) -> int:
    return len(list(out.glob("*/summary.json")))


def _all_once(cluster: Cluster, out: Path) -> None:
    """Every case finished exactly once (one end line), and sweep.json lists them all."""
    starts, ends = cluster.runs()
    assert len(ends) == CASES and set(ends.values()) == {1}, ends
    assert all(n <= 2 for n in starts.values()), starts  # a second start only for a case whose worker died
    assert len(json.loads((out / "sweep.json").read_text())["cases"]) == CASES


@pytest.mark.extended  # ~15-20 s of real cluster processes: the extended tier keeps the README's under budget
def test_a_worker_killed_with_kill_9_mid_study_loses_no_case_and_repeats_none(cluster):
    cluster.scheduler()
    victim, _ = cluster.worker(), cluster.worker()
    out = cluster.tmp / "out"
    study = cluster.start(*_sweep(cluster, out, "--scheduler", cluster.address))
    _wait(lambda: sum(cluster.runs()[0].values()) >= 2, 180, "both workers to take a case")
    cluster.kill(victim)  # kill -9, mid-case
    cluster.worker()      # a replacement, as a cluster manager would start
    _wait(lambda: study.poll() is not None, 300, "the study to finish")
    assert study.returncode == 0
    _all_once(cluster, out)


@pytest.mark.extended  # ~15-20 s of real cluster processes: the extended tier keeps the README's under budget
def test_a_scheduler_restarted_mid_study_stops_it_clearly_and_the_rerun_resumes(cluster):
    scheduler = cluster.scheduler()
    cluster.worker()
    out = cluster.tmp / "out"
    study = subprocess.Popen(_sweep(cluster, out, "--scheduler", cluster.address), cwd=cluster.tmp, env=cluster.env,
                             start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    cluster.procs.append(study)
    _wait(lambda: _finished(out) >= 1, 180, "a first finished case")
    cluster.kill(scheduler)
    _, err = study.communicate(timeout=180)
    if study.returncode != 0:  # stopped: one clear message, no traceback
        assert study.returncode == 2 and "lost the Dask scheduler" in err and "Traceback" not in err, err[-3000:]
    before = {p.parent.name: p.stat().st_mtime_ns for p in out.glob("*/summary.json")}
    for p in list(cluster.procs):
        if p is not study:
            cluster.kill(p)
    cluster.scheduler()   # the same address again
    cluster.worker()
    rerun = subprocess.run(_sweep(cluster, out, "--scheduler", cluster.address), cwd=cluster.tmp, env=cluster.env,
                           capture_output=True, text=True, timeout=300)
    assert rerun.returncode == 0, rerun.stderr[-3000:]
    after = {p.parent.name: p.stat().st_mtime_ns for p in out.glob("*/summary.json")}
    assert all(after[k] == v for k, v in before.items())  # finished cases were not run again
    cases = json.loads((out / "sweep.json").read_text())["cases"]
    assert sum(c["resumed"] for c in cases) == len(before)
    _all_once(cluster, out)


@pytest.mark.extended  # ~15-20 s of real cluster processes: the extended tier keeps the README's under budget
def test_a_case_that_meets_a_full_disk_on_a_worker_stops_the_study_and_the_rerun_resumes(cluster):
    cluster.scheduler()
    normal = dict(cluster.env)
    cluster.env.update({"FULL_DISK_CASE": "02-mass=7kg", "CASE_DELAY": "1"})  # the worker's disk is full
    full = cluster.worker()
    out = cluster.tmp / "out"
    stopped = subprocess.run(_sweep(cluster, out, "--scheduler", cluster.address), cwd=cluster.tmp, env=cluster.env,
                             capture_output=True, text=True, timeout=300)
    assert stopped.returncode == 3, stopped.stderr[-3000:]
    assert "case 02-mass=7kg failed and the study stopped" in stopped.stderr and "Traceback" not in stopped.stderr
    starts, ends = cluster.runs()
    assert starts["02-mass=7kg"] == 1 and "02-mass=7kg" not in ends  # not retried on the same full disk
    assert len(starts) < CASES and not (out / "02-mass=7kg" / "summary.json").exists()
    cluster.kill(full)
    cluster.env = normal  # space freed
    cluster.worker()
    rerun = subprocess.run(_sweep(cluster, out, "--scheduler", cluster.address), cwd=cluster.tmp, env=cluster.env,
                           capture_output=True, text=True, timeout=300)
    assert rerun.returncode == 0, rerun.stderr[-3000:]
    _all_once(cluster, out)


@pytest.mark.extended  # ~15-20 s of real cluster processes: the extended tier keeps the README's under budget
def test_a_second_sweep_on_the_same_folder_is_refused_while_the_first_runs(cluster):
    out = cluster.tmp / "out"
    first = cluster.start(*_sweep(cluster, out, "--workers", "0"))
    _wait(lambda: (out / ".pantocat.lock").exists(), 180, "the first study's lock")
    second = subprocess.run(_sweep(cluster, out, "--workers", "0"), cwd=cluster.tmp, env=cluster.env,
                            capture_output=True, text=True, timeout=120)
    assert second.returncode == 2, second.stderr[-2000:]
    assert "another pantocat study is writing into this folder" in second.stderr and "Traceback" not in second.stderr
    _wait(lambda: first.poll() is not None, 300, "the first study to finish")
    assert first.returncode == 0
    _all_once(cluster, out)
    assert not (out / ".pantocat.lock").exists()
