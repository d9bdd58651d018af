"""Bad study input stops with exit code 2, names the file and the key (or the address), writes nothing."""
import subprocess
import sys

import pytest
import yaml

from tests.conftest import MODELS, ROOT
from tests.conftest import tiny_simulation


def run(args, cwd):
    env_py = [sys.executable, "-m", "pantocat"]
    import os
    env = {**os.environ, "EXUDYN_SUPPRESS_UI_WINDOW_OPEN": "1", "MPLBACKEND": "Agg", "PYTHONPATH": str(ROOT)}
    return subprocess.run(env_py + args, cwd=cwd, env=env, capture_output=True, text=True, timeout=120)


def optimisation(tmp_path, **change):
    data = {"name": "bad", "simulation": str(tiny_simulation(tmp_path)),
            "variables": [{"path": "pantograph.head_suspension.stiffness", "bounds": ["200 N/m", "3500 N/m"]}],
            "budget": 4}
    data.update(change)
    (tmp_path / "bad-opt.yaml").write_text(yaml.safe_dump(data))
    return "bad-opt.yaml"


@pytest.mark.parametrize("change, key, message", [
    ({"variables": [{"path": "pantograph.head_suspension.stifness", "bounds": ["1 N/m", "2 N/m"]}]},
     "variables[0].path", "parameter path 'pantograph.head_suspension.stifness': unknown field 'stifness' under "
                          "'pantograph.head_suspension'; allowed fields: piston_area, rod_area"),
    ({"variables": [{"path": "pantograph.head_suspension.stiffness", "bounds": ["3500 N/m", "200 N/m"]}]},
     "variables[0].bounds", "low must be below high"),
    ({"variables": [{"path": "pantograph.head_suspension.stiffness", "bounds": [200, 3500]}]},
     "variables[0].bounds", "needs a unit"),
    ({"budget": 0}, "budget", "must be at least 1 simulation, got 0"),
])
def test_bad_optimisation_exits_2_naming_file_and_key_and_writes_nothing(tmp_path, change, key, message):
    f = optimisation(tmp_path, **change)
    r = run(["optimise", f, "--out", "out", "--workers", "0"], tmp_path)
    assert r.returncode == 2, r.stderr
    assert f"bad-opt.yaml: {key}: {message}" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "out").exists()


def test_unknown_parameter_path_in_a_case_study_exits_2(tmp_path):
    (tmp_path / "bad-cases.yaml").write_text(yaml.safe_dump({
        "name": "bad", "simulation": str(tiny_simulation(tmp_path)),
        "cases": [{"name": "a", "parameters": {"pantograph.masses.bow.mass": "5 kg"}}]}))
    r = run(["sweep", "bad-cases.yaml", "--out", "out", "--workers", "0"], tmp_path)
    assert r.returncode == 2
    assert "bad-cases.yaml: cases[0].parameters.pantograph.masses.bow.mass: parameter path " \
           "'pantograph.masses.bow.mass': no item 'bow' under 'pantograph.masses'; items: head, frame, base" in r.stderr
    assert not (tmp_path / "out").exists()


def test_unreachable_scheduler_exits_2_naming_the_address(tmp_path):
    f = optimisation(tmp_path)
    r = run(["optimise", f, "--out", "out", "--scheduler", "tcp://127.0.0.1:9"], tmp_path)
    assert r.returncode == 2, r.stderr
    assert "--scheduler tcp://127.0.0.1:9: cannot reach the Dask scheduler" in r.stderr
    assert "Traceback" not in r.stderr and not (tmp_path / "out").exists()


def test_head_curve_of_a_pantograph_without_head_suspension_exits_2(tmp_path):
    r = run(["head-curve", str(MODELS / "pantographs" / "benchmark-3mass.yaml"), "--out", "out"], tmp_path)
    assert r.returncode == 2 and "no head_suspension section" in r.stderr
    assert not (tmp_path / "out").exists()


def test_fast_solver_refuses_head_suspensions_with_a_config_error(tmp_path):
    from pantocat.config.simulation import load_simulation
    from pantocat.errors import ConfigError

    f = tiny_simulation(tmp_path)
    data = yaml.safe_load(f.read_text())
    data["solver"] = {"mode": "linear"}
    f.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError) as exc:
        load_simulation(f)
    assert "sim.yaml: solver.mode: mode 'fast' integrates its own lumped chain without head suspensions; " \
           "pantograph 'p' has a pneumatic head suspension (use mode 'monolithic' or 'cosim' or 'fast_cosim')" in str(exc.value)
