"""The ``flexible:`` section of a multibody body: the shipped variant loads with its tube geometry,
bad geometry, material, mesh or interfaces are refused with file and key, and a planar (2D) run of
a pantograph with a flexible body is refused clearly."""
import copy

import numpy as np
import pytest
import yaml

from pantocat.config.pantograph import load_pantograph, pantograph_mapping
from pantocat.errors import ConfigError
from tests.conftest import run_cli
from tests.conftest import MODELS, STUDIES

FLEX_FILE = MODELS / "pantographs" / "generic-highspeed-multibody-flexible-rods.yaml"


@pytest.fixture(scope="module")
def flex_data() -> dict:
    return pantograph_mapping(FLEX_FILE)  # a variant: merged with its base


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


def test_a_joint_off_the_interfaces_is_refused_also_on_a_flexible_actuated_body(flex_data, tmp_path):
    """A flexible actuated body is built (its piston torque acts at its pivot interface), but its
    joints must still attach at its interfaces."""
    data = copy.deepcopy(flex_data)
    _lower_rod(data)["interfaces"] = ["B"]
    data["bodies"][0] = {"name": "lower_arm", "kind": "flexible", "flexible": copy.deepcopy(_lower_rod(flex_data))}
    data["bodies"][0]["flexible"]["axis"] = ["A", "K"]
    data["bodies"][0]["flexible"]["interfaces"] = ["A", "K"]
    probs = _problems(data, tmp_path)
    assert any("joints[3].point: attaches flexible body 'lower_rod' at point 'C'" in p for p in probs), probs
    assert any("joints[5].point: attaches flexible body 'lower_arm' at point 'D'" in p for p in probs), probs
    assert not any("actuated body" in p for p in probs), probs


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


# -- shape: frame (config/frame.py) ------------------------------------------------------------
RIGID_FILE = MODELS / "pantographs" / "generic-highspeed-multibody.yaml"
FULL_FILE = MODELS / "pantographs" / "generic-highspeed-multibody-flexible-full.yaml"
PARTIAL_FILE = MODELS / "pantographs" / "generic-highspeed-multibody-flexible-partial.yaml"


@pytest.fixture(scope="module")
def full_data() -> dict:
    return pantograph_mapping(FULL_FILE)


def test_partial_and_full_variants_load_with_frame_bodies_of_the_rigid_masses():
    rigid = load_pantograph(RIGID_FILE)
    partial, full = load_pantograph(PARTIAL_FILE), load_pantograph(FULL_FILE)
    assert [b.kind for b in partial.bodies] == ["rigid", "flexible", "flexible", "flexible", "flexible"]
    assert all(b.kind == "flexible" for b in full.bodies)
    for b in full.bodies:
        print(f"{b.name}: {b.flexible.shape} {b.mass:.3f} kg (rigid file {rigid.body(b.name).mass:g} kg)")
        assert b.mass == pytest.approx(rigid.body(b.name).mass, rel=0.01)
    bow = full.body("bow").flexible
    assert bow.shape == "frame" and bow.interfaces == ("SR", "H", "E", "BC", "SF") and len(bow.members) == 4
    # the local frame is the chord: from the first interface (SR) towards the last (SF), along +x
    assert bow.interface_points[0] == pytest.approx((0.0, 0.0, 0.0))
    assert bow.interface_points[-1] == pytest.approx((0.5, 0.0, 0.0))
    assert bow.interface_points[1] == pytest.approx((0.25, -0.08, 0.0))   # H, 80 mm below the seats
    arm = full.body("upper_arm").flexible
    assert [m.points for m in arm.members] == [("K", "H"), ("K", "C")]
    assert full.provenance["bodies[1].flexible.material.density"].label == "assumed"
    assert all(b.flexible.damping_ratio == 0.02 for b in full.bodies)
    assert full.provenance["bodies[4].flexible.damping_ratio"].label == "assumed"


def _frame(points, members, **extra):
    from pantocat.config.fields import Reader
    from pantocat.config.flexible import read_flexible

    data = {"shape": "frame", "outer_diameter": "30 mm", "wall": "5 mm", "members": members,
            "material": {k: {"value": v, "provenance": "assumed", "source": "test"}
                         for k, v in (("youngs_modulus", "70 GPa"), ("poissons_ratio", 0.33),
                                      ("density", "2700 kg/m**3"))},
            "mesh_size": "10 mm", "modes": 4, "interfaces": list(points)[:2], **extra}
    r = Reader("t.yaml", data, "flexible")
    body = read_flexible(r, points)
    r.raise_if_problems()
    return body


def test_frame_mass_properties_are_the_tubes_the_junction_sphere_inside_collinear_members():
    area = np.pi * (0.015 ** 2 - 0.010 ** 2)
    one = _frame({"A": (0.0, 0.0), "B": (0.6, 0.8)}, [{"points": ["A", "B"]}])
    assert one.mass == pytest.approx(2700 * area * 1.0, rel=1e-6)
    assert one.centre_of_mass == pytest.approx((0.3, 0.4), abs=1e-9)
    assert one.inertia == pytest.approx(one.mass * (3 * (0.015 ** 2 + 0.010 ** 2) + 1.0) / 12, rel=1e-6)
    split = _frame({"A": (0.0, 0.0), "B": (0.6, 0.8), "M": (0.24, 0.32)},
                   [{"points": ["A", "M"]}, {"points": ["M", "B"]}])
    assert split.mass == pytest.approx(one.mass, rel=1e-6)
    # an L: two tubes plus the corner (the sphere fills the gap outside the bend, the overlap counts once)
    ell = _frame({"A": (0.0, 0.0), "B": (0.5, 0.0), "C": (0.5, 0.5)}, [{"points": ["A", "B"]}, {"points": ["B", "C"]}])
    assert 2700 * area * 0.985 < ell.mass < 2700 * area * 1.0


def _upper_arm(data: dict) -> dict:
    return data["bodies"][1]["flexible"]


@pytest.mark.parametrize("change, key, message", [
    (lambda f: f.update(wall="0 mm"), "bodies[1].flexible.wall", "must be > 0"),
    (lambda f: f["members"][0].update(wall="-1 mm"), "bodies[1].flexible.members[0].wall", "must be > 0"),
    (lambda f: f["members"][1].update(points=["K", "Q"]), "bodies[1].flexible.members[1].points[1]",
     "point 'Q' is not defined"),
    (lambda f: f["members"][1].update(points=["K", "K"]), "bodies[1].flexible.members[1].points",
     "a member of zero length"),
    (lambda f: f.update(interfaces=["K", "C", "H", "E"]), "bodies[1].flexible.interfaces[3]", "off the frame"),
    (lambda f: f.update(modes=0), "bodies[1].flexible.modes", "must be >= 1, got 0"),
    (lambda f: f["material"]["youngs_modulus"].update(value=70e9),
     "bodies[1].flexible.material.youngs_modulus.value", "needs a unit"),
    (lambda f: f.update(interface_radius="0.1 m"), "bodies[1].flexible.interfaces", "overlap"),
    (lambda f: f.update(members=[]), "bodies[1].flexible.members", "non-empty list"),
    (lambda f: f.update(damping_ratio=0.02), "bodies[1].flexible.damping_ratio", "needs a value and its provenance"),
    (lambda f: f["damping_ratio"].update(value=-0.1), "bodies[1].flexible.damping_ratio.value", "must be >= 0"),
])
def test_bad_frame_input_is_refused_with_file_and_key(full_data, tmp_path, change, key, message):
    data = copy.deepcopy(full_data)
    change(_upper_arm(data))
    probs = _problems(data, tmp_path)
    assert any(p.startswith(f"{tmp_path / 'bad.yaml'}: {key}: ") and message in p for p in probs), probs


def test_bad_frame_input_exits_2_from_modes_and_writes_nothing(full_data, tmp_path):
    import subprocess
    import sys

    from tests.conftest import ROOT

    data = copy.deepcopy(full_data)
    _upper_arm(data)["members"][1]["points"] = ["K", "K"]
    f = tmp_path / "bad.yaml"
    f.write_text(yaml.safe_dump(data), encoding="utf-8")
    env = {"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin", "EXUDYN_SUPPRESS_UI_WINDOW_OPEN": "1",
           "MPLBACKEND": "Agg", "PANTOCAT_CACHE": str(tmp_path / "cache"), "HOME": str(tmp_path)}
    r = subprocess.run([sys.executable, "-m", "pantocat", "modes", str(f), "--out", str(tmp_path / "o")],
                       cwd=tmp_path, capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 2, r.stderr
    assert f"{f}: bodies[1].flexible.members[1].points: " in r.stderr and "zero length" in r.stderr
    assert "Traceback" not in r.stderr
    assert not (tmp_path / "o").exists() and not list((tmp_path / "cache").rglob("*.npz"))


def test_a_flexible_head_body_may_have_a_slanted_chord(full_data, tmp_path):
    """The strips' slides are turned from the chord frame back to the bow's frame (the physics:
    tests/pantograph/test_flexible_bow_chord.py), so any interface order is accepted."""
    data = copy.deepcopy(full_data)
    bow = next(b for b in data["bodies"] if b["name"] == "bow")
    bow["flexible"]["interfaces"] = ["H", "SF", "SR", "BC", "E"]
    f = tmp_path / "slanted.yaml"
    f.write_text(yaml.safe_dump(data), encoding="utf-8")
    model = load_pantograph(f)
    assert abs(model.body("bow").flexible.direction[1]) > 0.5
