"""The ``flexible:`` section of a multibody body: the shipped variant loads with its tube geometry,
bad geometry, material, mesh or interfaces are refused with file and key, and a planar (2D) run of
a pantograph with a flexible body is refused clearly."""
import copy

import numpy as np
import pytest
import yaml

from pantocat.config.pantograph import load_pantograph
from pantocat.errors import ConfigError
from tests.cli.test_cli_errors import run_cli
from tests.conftest import MODELS, STUDIES

FLEX_FILE = MODELS / "pantographs" / "generic-highspeed-multibody-flexible-rods.yaml"


@pytest.fixture(scope="module")
def flex_data() -> dict:
    return yaml.safe_load(FLEX_FILE.read_text(encoding="utf-8"))


def _problems(data, tmp_path) -> list[str]:
    f = tmp_path / "bad.yaml"
    f.write_text(yaml.safe_dump(data), encoding="utf-8")
    with pytest.raises(ConfigError) as exc:
        load_pantograph(f)
    return [str(p) for p in exc.value.problems]


def _lower_rod(data: dict) -> dict:
    return data["bodies"][2]["flexible"]


def test_flexible_rods_load_with_tube_mass_and_interfaces_at_the_eyes():
    m = load_pantograph(FLEX_FILE)
    rod = m.body("lower_rod")
    assert rod.kind == "flexible" and m.body("upper_arm").kind == "rigid"
    f = rod.flexible
    pts = m.point_map
    assert f.length == pytest.approx(np.linalg.norm(pts["C"] - pts["B"]))
    assert f.inner_diameter == pytest.approx(0.026)
    assert f.interfaces == ("B", "C") and f.interface_positions == pytest.approx((0.0, f.length))
    # mass of a steel tube 30 x 2 mm, 1.958 m: rho pi (Ro^2 - Ri^2) L
    assert rod.mass == pytest.approx(7850 * np.pi * (0.015 ** 2 - 0.013 ** 2) * f.length)
    assert rod.centre_of_mass == pytest.approx(tuple((pts["B"] + pts["C"]) / 2))
    assert m.provenance["bodies[2].flexible.material.youngs_modulus"].label == "assumed"


@pytest.mark.parametrize("change, key, message", [
    (lambda f: f.update(wall="0 mm"), "bodies[2].flexible.wall", "must be > 0"),
    (lambda f: f.update(wall="-1 mm"), "bodies[2].flexible.wall", "must be > 0"),
    (lambda f: f.update(wall="15 mm"), "bodies[2].flexible.wall", "is not less than the outer radius"),
    (lambda f: f.update(interfaces=["B", "K"]), "bodies[2].flexible.interfaces[1]", "off the body"),
    (lambda f: f.update(modes=0), "bodies[2].flexible.modes", "must be >= 1, got 0"),
    (lambda f: f["material"]["youngs_modulus"].update(value=210e9),
     "bodies[2].flexible.material.youngs_modulus.value", "needs a unit"),
    (lambda f: f["material"]["density"].update(value="7850"),
     "bodies[2].flexible.material.density.value", "needs a unit"),
    (lambda f: f["material"].update(density="7850 kg/m**3"),
     "bodies[2].flexible.material.density", "needs a value and its provenance"),
    (lambda f: f.update(inner_diameter="26 mm"), "bodies[2].flexible.wall", "one of the two"),
    (lambda f: f.update(axis=["B", "Q"]), "bodies[2].flexible.axis[1]", "point 'Q' is not defined"),
    (lambda f: f.update(mesh_size="3 m"), "bodies[2].flexible.mesh_size", "longer than the body"),
])
def test_bad_flexible_input_is_refused_with_file_and_key(flex_data, tmp_path, change, key, message):
    data = copy.deepcopy(flex_data)
    change(_lower_rod(data))
    probs = _problems(data, tmp_path)
    assert any(p.startswith(f"{tmp_path / 'bad.yaml'}: {key}: ") and message in p for p in probs), probs


def test_a_joint_off_the_interfaces_and_a_flexible_actuated_body_are_refused(flex_data, tmp_path):
    data = copy.deepcopy(flex_data)
    _lower_rod(data)["interfaces"] = ["B"]
    data["bodies"][0] = {"name": "lower_arm", "kind": "flexible", "flexible": copy.deepcopy(_lower_rod(flex_data))}
    probs = _problems(data, tmp_path)
    assert any("joints[3].point: attaches flexible body 'lower_rod' at point 'C'" in p for p in probs), probs
    assert any("bodies[0].kind: 'lower_arm' is the actuated body" in p for p in probs), probs


def test_mass_given_on_a_flexible_body_is_refused(flex_data, tmp_path):
    data = copy.deepcopy(flex_data)
    data["bodies"][2]["mass"] = {"value": "2 kg", "provenance": "assumed"}
    probs = _problems(data, tmp_path)
    assert any("bodies[2].mass: a flexible body's mass follows from its 'flexible' geometry" in p for p in probs)


def test_planar_runs_of_a_flexible_pantograph_are_refused(tmp_path):
    """static-force builds the planar linkage; a simulation file runs the planar model unless it
    says dimensions: 3 (frf builds a flexible pantograph in 3D: tests/solver/test_multibody_flexible3d.py)."""
    for cmd in ("static-force",):
        r = run_cli(cmd, str(FLEX_FILE), "--out", str(tmp_path / cmd), cwd=tmp_path)
        assert r.returncode == 2, r.stderr
        assert f"{FLEX_FILE}: bodies[2].kind: flexible bodies need dimensions: 3" in r.stderr
        assert "Traceback" not in r.stderr and not (tmp_path / cmd).exists()
    sim = yaml.safe_load((STUDIES / "en50318-300kmh-multibody.yaml").read_text())
    sim["catenary"] = str(MODELS / "catenaries" / "en50318-2002.yaml")
    sim["pantographs"][0]["model"] = str(FLEX_FILE)
    f = tmp_path / "sim.yaml"
    f.write_text(yaml.safe_dump(sim))
    r = run_cli("run", str(f), "--out", str(tmp_path / "run"), cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    assert "sim.yaml: pantographs[0].model: " in r.stderr and "flexible bodies need dimensions: 3" in r.stderr
    assert "lower_rod, upper_rod" in r.stderr and "Traceback" not in r.stderr and not (tmp_path / "run").exists()


def test_the_co_simulations_take_a_flexible_pantograph_on_a_planar_line():
    """cosim and fast_cosim build the pantograph in a system of its own, in 3D when it has flexible
    bodies; the planar monolithic solver still refuses it (above). The runs themselves are compared
    with the monolithic 3D run in tests/solver/test_multibody_flexible3d.py (extended)."""
    from dataclasses import replace

    from pantocat.config.simulation import load_simulation, with_mode
    from pantocat.pantograph import own_system_dimensions

    cfg = load_simulation(STUDIES / "en50318-300kmh-multibody-flexible-fast.yaml")
    assert cfg.dimensions == 2 and cfg.solver.mode == "fast_cosim"
    assert own_system_dimensions(cfg.pantographs[0].model) == 3
    assert own_system_dimensions(load_simulation(STUDIES / "en50318-300kmh-multibody-fast.yaml").pantographs[0].model) == 2
    assert replace(cfg, solver=with_mode(cfg.solver, "cosim")).solver.mode == "cosim"
