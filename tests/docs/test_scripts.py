"""The scripts behind the figures in docs/ run end to end (``--quick``: a short stretch; the
figures in the docs come from their full runs)."""
import json
import re
import subprocess
import sys

import pytest

from tests.conftest import ROOT

SCRIPTS = ROOT / "docs" / "scripts"


def run_script(name: str, *args: str, cwd) -> str:
    env = {"PYTHONPATH": str(ROOT), "MPLBACKEND": "Agg", "EXUDYN_SUPPRESS_UI_WINDOW_OPEN": "1", "PATH": "/usr/bin:/bin"}
    done = subprocess.run([sys.executable, str(SCRIPTS / name), *args, "--quick"], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    return done.stdout


@pytest.mark.extended  # both solvers again: their agreement is asserted by tests/studies/test_validation_en50318.py
def test_fast_vs_ancf_script_compares_the_two_solvers(tmp_path):
    out = run_script("fast_vs_ancf.py", str(tmp_path / "fig.png"), cwd=tmp_path)
    assert (tmp_path / "fig.png").stat().st_size > 10_000
    mean = re.search(r"mean_N\s+ANCF\s+([\d.]+)\s+fast\s+([\d.]+)\s+([-+][\d.]+) %", out)
    assert mean and abs(float(mean.group(3))) < 5.0, out


def test_fast_solver_accuracy_script_prints_its_table(tmp_path):
    out = run_script("fast_solver_accuracy.py", cwd=tmp_path)
    rows = [line for line in out.splitlines() if re.match(r"\| [\d.]+ \| [\d.]+ \|", line)]
    assert len(rows) == 2
    sigmas = [float(r.split("|")[3]) for r in rows]
    assert all(s > 0 for s in sigmas)


@pytest.mark.validation
def test_cosim_measurements_script_writes_its_json_and_figure(tmp_path):
    run_script("cosim_measurements.py", str(tmp_path / "img"), cwd=tmp_path)
    data = json.loads((tmp_path / "img" / "cosim-measurements.json").read_text())
    assert {"full", "full_force", "full_lagged", "full_vs_h", "convergence", "interpolation"} <= set(data)
    assert (tmp_path / "img" / "cosim-vs-monolithic.png").is_file()
    assert data["full"]["rms_filtered_diff_N"] < 5.0


@pytest.mark.extended
def test_speed_measurements_script_prints_its_results(tmp_path):
    out = run_script("speed_measurements.py", cwd=tmp_path)
    results = {k: v for line in out.splitlines() if line.startswith("{") for k, v in json.loads(line).items()}
    assert {"step_ms_compiled_0", "multibody_fast_vs_ancf", "cost_exponent"} <= set(results)
    assert abs(results["multibody_fast_vs_ancf"]["mean_N"]["rel_diff"]) < 0.02
    assert results["spans_10_four_pantographs"]["peak_memory_MiB"] < 2048


@pytest.mark.extended
def test_optimise_throughput_script_runs_one_and_two_workers_with_the_same_designs(tmp_path):
    out = run_script("optimise_throughput.py", "--out", str(tmp_path / "img"), cwd=tmp_path)
    record = json.loads((tmp_path / "img" / "optimise-throughput.json").read_text())
    assert [r["workers"] for r in record["runs"]] == [1, 2] and record["same_evaluations"], out
    assert all(r["evaluations"] == 4 and r["wall_s"] > 0 for r in record["runs"])


def test_multibody_3d_figure_script_draws_the_3d_pantograph(tmp_path):
    out = run_script("multibody_3d_figure.py", str(tmp_path / "mb3d.png"), cwd=tmp_path)
    assert "wrote" in out and (tmp_path / "mb3d.png").stat().st_size > 5_000


@pytest.mark.extended
def test_switch_measurements_script_compares_step_mesh_and_mirror(tmp_path):
    out = run_script("switch_measurements.py", str(tmp_path), cwd=tmp_path)
    assert (tmp_path / "switch-pass.png").stat().st_size > 10_000
    data = json.loads((tmp_path / "switch-measurements.json").read_text())
    ref = data["reference"]["switch"]["peak_horn_normal_N"]
    assert ref > 0
    for case in ("step_halved", "elements_halved"):
        assert abs(data[case]["switch"]["peak_horn_normal_N"] / ref - 1) <= 0.05, case
    assert data["mirrored"]["switch"]["peak_horn_normal_N"] == pytest.approx(ref, rel=0.01)
    assert "reference" in out


@pytest.mark.extended
def test_multibody_3d_fast_script_prints_its_table(tmp_path):
    out = run_script("multibody_3d_fast.py", cwd=tmp_path)
    rows = re.findall(r"\| (mean_N|std_N) \| ([\d.]+) \| ([\d.]+) \| ([-+][\d.]+) % \|", out)
    assert [r[0] for r in rows] == ["mean_N", "std_N"] and all(abs(float(r[3])) < 3.0 for r in rows), out
    assert "zones the same: True" in out


def test_summary_pair_script_puts_two_summaries_side_by_side(tmp_path):
    def summary(solver, mean):
        stats = {"mean_N": mean, "std_N": 10.0, "max_N": 200.0, "min_N": 50.0, "stat_max_N": 180.0,
                 "stat_min_N": 60.0, "contact_loss_pct": 0.0}
        return {"solver": solver, "wall_time_s": 1.0, "steps": 10, "pantographs": [{"name": "lead", "stats": stats}]}
    for name, s in (("a", summary("monolithic", 150.0)), ("b", summary("cosim", 151.5))):
        (tmp_path / name).mkdir()
        (tmp_path / name / "summary.json").write_text(json.dumps(s))
    env = {"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"}
    done = subprocess.run([sys.executable, str(SCRIPTS / "summary_pair.py"), str(tmp_path / "a"), str(tmp_path / "b")],
                          env=env, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert "| lead | mean | 150.00 | 151.50 | +1.50 (+1.00 %) |" in done.stdout
    assert "| lead | σ | 10.00 | 10.00 | +0.00 (+0.00 %) |" in done.stdout
