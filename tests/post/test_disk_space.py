"""Disk space as a resource: the files a run writes are estimated and checked before it starts
(exit 2, nothing written); a write that finds the disk full ends with one message naming the file
(exit 3), no traceback, no half-written or ``.part`` file, the statistics still written; a study
stops at that case and resumes once space is freed."""
from __future__ import annotations

import errno
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from pantocat import cli, machine
from pantocat.errors import DiskFullError
from pantocat.post import output
from tests.conftest import MODELS, ROOT

SIM = {"name": "tiny", "catenary": str(MODELS / "catenaries" / "tram-trolley-30m.yaml"),
       "pantographs": [{"name": "p", "model": str(MODELS / "pantographs" / "benchmark-3mass.yaml"), "start": "40 m"}],
       "speed": "60 km/h", "distance": "6 m", "analysis": {"section": ["41 m", "45 m"]}}


def _sim(folder: Path, **outputs) -> Path:
    path = folder / "sim.yaml"
    path.write_text(yaml.safe_dump({**SIM, **({"outputs": outputs} if outputs else {})}))
    return path


def _leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.rglob("*") if p.name.endswith(".part"))


def _enospc(*_a, **_k):
    raise OSError(errno.ENOSPC, "No space left on device")


def test_a_write_that_finds_the_disk_full_leaves_no_part_file_and_names_the_file(tmp_path):
    def half(p: Path) -> None:
        p.write_bytes(b"x" * 1000)  # part of the file, then the disk is full
        _enospc()

    with pytest.raises(DiskFullError) as err:
        output.atomic_path(tmp_path / "big.npz", half)
    assert err.value.file == str(tmp_path / "big.npz") and err.value.needed_bytes == 1000
    assert "big.npz" in str(err.value) and "free there" in str(err.value)
    assert list(tmp_path.iterdir()) == []


def test_another_error_of_a_write_is_raised_as_it_is(tmp_path):
    def denied(p: Path) -> None:
        raise OSError(errno.EACCES, "Permission denied")

    with pytest.raises(OSError) as err:
        output.atomic_path(tmp_path / "a.json", denied)
    assert not isinstance(err.value, DiskFullError) and list(tmp_path.iterdir()) == []


@pytest.fixture(scope="module")
def finished_run(tmp_path_factory):
    """One short run with every file (the Exudyn solver: a solution file)."""
    folder = tmp_path_factory.mktemp("full")
    assert cli.main(["run", str(_sim(folder)), "--out", str(folder / "out")]) == 0
    return folder / "out"


def test_the_estimate_of_each_file_is_above_what_the_run_wrote_but_not_far(finished_run):
    from pantocat.config.simulation import load_simulation
    from pantocat.post.disk import run_files

    est = run_files(load_simulation(finished_run.parent / "sim.yaml"))
    wrote = {p.name: p.stat().st_size for p in finished_run.iterdir()}
    for name in ("solution.sol", "timeseries.csv", "geometry.json", "report.html"):
        assert wrote[name] <= est[name] <= 4 * wrote[name] + 50e3, (name, wrote[name], est[name])
    total = sum(wrote.values())
    assert total <= sum(est.values()) <= 3 * total + 200e3


def test_a_run_whose_files_do_not_fit_is_refused_before_it_starts(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(machine.shutil, "disk_usage", lambda p: shutil._ntuple_diskusage(10**9, 10**9 - 10**5, 10**5))
    out = tmp_path / "out"
    assert cli.main(["run", str(_sim(tmp_path)), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "sim.yaml: outputs.files:" in err and "100.0 kB free" in err and "solution.sol" in err
    assert "files: statistics" in err and "Traceback" not in err
    assert not out.exists()


def test_a_disk_that_fills_during_the_writes_ends_with_exit_3_and_the_statistics(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(output.np, "savetxt", _enospc)  # timeseries.csv does not fit
    out = tmp_path / "out"
    assert cli.main(["run", str(_sim(tmp_path)), "--out", str(out)]) == 3
    err = capsys.readouterr().err
    assert f"to write {out / 'timeseries.csv'}" in err and "needs ~" in err and "Traceback" not in err
    assert _leftovers(tmp_path) == [] and not (out / "timeseries.csv").exists()
    summary = json.loads((out / "summary.json").read_text())
    assert summary["incomplete"]["files_not_written"] == [str(out / "timeseries.csv")]
    assert summary["pantographs"][0]["stats"]["mean_N"] > 0


def test_a_solution_file_cut_by_a_full_disk_is_not_kept(tmp_path, monkeypatch, capsys, finished_run):
    """Exudyn does not report a failed write: a solution file cut short (as a full disk leaves it)
    is found by its missing end mark, removed, and the run ends with exit 3."""
    from pantocat.solver import scaffold

    whole = (finished_run / "solution.sol").read_bytes()
    real_keep = scaffold.RunScaffold.keep_solution

    def cut_then_keep(self):
        if self._tmp is not None:
            self._tmp.write_bytes(whole[: len(whole) // 2])  # what a full disk leaves
        real_keep(self)

    monkeypatch.setattr(scaffold.RunScaffold, "keep_solution", cut_then_keep)
    out = tmp_path / "out"
    assert cli.main(["run", str(_sim(tmp_path)), "--out", str(out)]) == 3
    err = capsys.readouterr().err
    assert f"to write {out / 'solution.sol'}" in err and "Traceback" not in err
    assert not (out / "solution.sol").exists() and _leftovers(tmp_path) == []
    assert json.loads((out / "summary.json").read_text())["incomplete"]["files_not_written"] == [str(out / "solution.sol")]
    assert (out / "timeseries.csv").is_file()


def test_the_solution_file_check_counts_whole_rows(finished_run, tmp_path):
    from pantocat.solver.solution_file import inspect

    path = finished_run / "solution.sol"
    state = inspect(path)
    assert state.whole and state.rows == 37 and abs(state.last_time - 0.36) < 1e-9  # 6 m at 60 km/h: 0.36 s, 10 ms apart
    cut = tmp_path / "cut.sol"
    cut.write_bytes(path.read_bytes()[: state.header_bytes + 3 * state.row_bytes])  # cut at a row's end
    assert not inspect(cut).whole and inspect(cut).rows == 3


def test_a_study_stops_at_the_case_that_does_not_fit_and_resumes_after(tmp_path, monkeypatch, capsys):
    _sim(tmp_path, files="statistics")
    study = tmp_path / "study.yaml"
    study.write_text(yaml.safe_dump({"name": "disk", "simulation": "sim.yaml",
                                     "grid": [{"path": "pantograph.masses.head.mass", "values": ["6 kg", "7 kg", "8 kg"]}]}))
    real = output.write_json
    calls = {"n": 0}

    def second_summary_full(path, data):
        if Path(path).name == "summary.json":
            calls["n"] += 1
            if calls["n"] == 2:  # the second case's summary.json meets a full disk
                return output.atomic_path(path, _enospc)
        return real(path, data)

    monkeypatch.setattr("pantocat.studies.run.write_json", second_summary_full)
    out = tmp_path / "out"
    argv = ["sweep", str(study), "--out", str(out), "--workers", "0"]
    assert cli.main(argv) == 3
    err = capsys.readouterr().err
    assert "study stopped with 1 of 3 cases finished" in err and "Traceback" not in err
    summaries = {p.parent.name: json.loads(p.read_text()) for p in out.glob("*/summary.json")}
    assert sorted(summaries) == ["00-mass=6kg", "01-mass=7kg"]  # the third never started
    assert "incomplete" not in summaries["00-mass=6kg"] and "incomplete" in summaries["01-mass=7kg"]  # marked failed
    assert not (out / "sweep.json").exists() and _leftovers(out) == []
    monkeypatch.setattr("pantocat.studies.run.write_json", real)  # space freed
    assert cli.main(argv) == 0
    cases = json.loads((out / "sweep.json").read_text())["cases"]
    assert [c["resumed"] for c in cases] == [True, False, False]


def _mount_tmpfs(folder: Path, size: str) -> str | None:
    """Mount a tmpfs of ``size`` on ``folder``; the reason when it cannot be."""
    if not shutil.which("mount") or os.geteuid() != 0:
        return "mounting a tmpfs needs root and mount(8)"
    folder.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(folder)], capture_output=True, text=True)
    return None if r.returncode == 0 else f"mount -t tmpfs failed: {r.stderr.strip()}"


@pytest.fixture
def small_disk(tmp_path):
    disk = tmp_path / "disk"
    why = _mount_tmpfs(disk, "1m")
    if why:
        pytest.skip(why)  # the monkeypatched tests above still run
    yield disk
    subprocess.run(["umount", str(disk)], check=False)


def test_a_real_1_mib_file_system(small_disk, tmp_path):
    """Refused before the start (exit 2, nothing written); with --force (no estimate), exit 3 with
    the message, no partial file, the statistics kept; statistics only: fits."""
    sim = _sim(tmp_path)
    env = {**os.environ, "PYTHONPATH": str(ROOT), "EXUDYN_SUPPRESS_UI_WINDOW_OPEN": "1", "MPLBACKEND": "Agg"}

    def run(*extra: str) -> subprocess.CompletedProcess:
        return subprocess.run([sys.executable, "-m", "pantocat", "run", str(sim), *extra], env=env,
                              capture_output=True, text=True, timeout=300)

    refused = run("--out", str(small_disk / "a"))
    assert refused.returncode == 2 and "outputs.files" in refused.stderr and not (small_disk / "a").exists()
    big = dict(SIM, distance="25 m", analysis={"section": ["41 m", "60 m"]})  # its solution file alone > 1 MiB
    sim.write_text(yaml.safe_dump(big))
    forced = run("--out", str(small_disk / "b"), "--force")
    assert forced.returncode == 3, forced.stderr[-2000:]
    assert "no space left on the device to write" in forced.stderr and "Traceback" not in forced.stderr
    assert _leftovers(small_disk) == [] and not (small_disk / "b" / "solution.sol").exists()
    assert "incomplete" in json.loads((small_disk / "b" / "summary.json").read_text())
    shutil.rmtree(small_disk / "b")
    fits = run("--out", str(small_disk / "c"), "--statistics-only")
    assert fits.returncode == 0, fits.stderr[-2000:]
    assert np.isfinite(json.loads((small_disk / "c" / "summary.json").read_text())["pantographs"][0]["stats"]["mean_N"])


def test_a_full_disk_while_caching_a_reduced_body_costs_a_rebuild_not_the_run(monkeypatch, tmp_path):
    """The reduced-body cache's write meets ENOSPC: the body built is returned, no part file is left."""
    import errno

    import numpy as np

    from pantocat.config.pantograph import load_pantograph
    from pantocat.pantograph import reduced_body, reduced_cache
    from tests.conftest import MODELS

    monkeypatch.setenv("PANTOCAT_CACHE", str(tmp_path))
    built = object()
    monkeypatch.setattr(reduced_body, "build_reduced", lambda flex, key: built)
    monkeypatch.setattr(reduced_body, "_to_arrays", lambda model: {"a": np.zeros(4)})

    def full(f, *args, **kwargs):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(reduced_cache.np, "savez", full)
    flex = next(b.flexible for b in load_pantograph(MODELS / "pantographs" / "generic-highspeed-multibody-flexible-full.yaml").bodies if b.flexible is not None)
    assert reduced_body.reduced_model(flex) is built
    left = [p.name for p in reduced_cache.cache_dir().glob("*") if p.suffix == ".npz" or ".part" in p.name]
    assert not left, f"a part file or a half-written body stayed: {left}"
