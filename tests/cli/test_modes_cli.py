"""``pantocat modes``: the reduced models of a pantograph's flexible bodies, their frequencies and
mode shapes; bad flexible input stops with exit code 2, file and key, and writes nothing."""
import copy
import json
import subprocess
import sys

import numpy as np
import pytest

# finite-element builds (NGSolve meshes, Craig-Bampton reductions: about a minute each here): the
# extended tier, run by CI beside the README's test command
pytestmark = pytest.mark.extended
import yaml

from pantocat.config.pantograph import pantograph_mapping
from tests.conftest import MODELS, ROOT
from tests.pantograph import timoshenko

FLEX_FILE = MODELS / "pantographs" / "generic-highspeed-multibody-flexible-rods.yaml"
RIGID_FILE = MODELS / "pantographs" / "generic-highspeed-multibody.yaml"


def run_modes(*args, cwd, cache):
    env = {"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin", "EXUDYN_SUPPRESS_UI_WINDOW_OPEN": "1",
           "MPLBACKEND": "Agg", "PANTOCAT_CACHE": str(cache), "HOME": str(cwd)}
    return subprocess.run([sys.executable, "-m", "pantocat", "modes", *args], cwd=cwd, capture_output=True,
                          text=True, env=env, timeout=600)


@pytest.fixture(scope="module")
def one_flexible_rod(tmp_path_factory) -> tuple:
    """The flexible-rods file with only the lower rod flexible (one FE build for this module)."""
    data, rigid = pantograph_mapping(FLEX_FILE), pantograph_mapping(RIGID_FILE)  # the variant merged
    data["bodies"][3] = rigid["bodies"][3]
    folder = tmp_path_factory.mktemp("modes")
    f = folder / "one-rod.yaml"
    f.write_text(yaml.safe_dump(data), encoding="utf-8")
    return f, folder / "cache", data


def test_modes_writes_the_rod_frequencies_near_timoshenko_and_the_mode_shapes(one_flexible_rod, tmp_path):
    f, cache, data = one_flexible_rod
    r = run_modes(str(f), "--out", str(tmp_path / "o"), cwd=tmp_path, cache=cache)
    assert r.returncode == 0, r.stderr
    result = json.loads((tmp_path / "o" / "modes.json").read_text())
    assert (tmp_path / "o" / "mode_shapes.png").stat().st_size > 10_000
    (rod,) = result["bodies"]
    assert rod["name"] == "lower_rod" and not rod["from_cache"]
    modes = result["pantograph_modes"]
    print(f"pantograph modes: flexible {np.round(modes['flexible_Hz'][:8], 2)} Hz, rigid twin "
          f"{np.round(modes['rigid_twin_Hz'][:8], 2)} Hz")
    assert modes["available"] is True and len(modes["flexible_Hz"]) > len(modes["rigid_twin_Hz"][:4])
    # the rigid twin is the flexible linkage with its modal coordinates held: each of its
    # frequencies bounds the flexible one's of the same rank from above (Rayleigh-Ritz); 1 %: each
    # linkage is linearised about its own equilibrium (the flexible one settled, deformed)
    n = len(modes["rigid_twin_Hz"])
    assert np.all(np.array(modes["flexible_Hz"][:n]) <= np.array(modes["rigid_twin_Hz"]) * 1.01)
    beam = timoshenko.tube(rod["length_m"], 0.030, 0.026, 210e9, 0.3, 7850.0)
    ref = timoshenko.frequencies(beam, ("free", "free"), 2, 400.0)
    print(f"lower rod free-free bending {rod['free_free_bending_Hz'][:2]} Hz, Timoshenko {ref} Hz; "
          f"build {rod['build_time_s']:.1f} s")
    assert rod["free_free_bending_Hz"][:2] == pytest.approx(ref, rel=0.02)
    assert rod["mass_kg"] == pytest.approx(rod["mass_geometry_kg"], rel=2e-3)
    assert rod["interfaces_held_bending_Hz"][0] > rod["free_free_bending_Hz"][0] * 0.95
    again = run_modes(str(f), "--out", str(tmp_path / "p"), cwd=tmp_path, cache=cache)
    assert again.returncode == 0, again.stderr
    cached = json.loads((tmp_path / "p" / "modes.json").read_text())["bodies"][0]
    print(f"cache hit: {cached['wall_time_s']:.3f} s for the body")
    assert cached["from_cache"] and cached["free_free_Hz"] == rod["free_free_Hz"] and cached["wall_time_s"] < 5


@pytest.mark.parametrize("change, key, message", [
    (lambda f: f.update(wall="0 mm"), "bodies[2].flexible.wall", "must be > 0"),
    (lambda f: f.update(interfaces=["B", "K"]), "bodies[2].flexible.interfaces[1]", "off the body"),
    (lambda f: f.update(modes=0), "bodies[2].flexible.modes", "must be >= 1, got 0"),
    (lambda f: f["material"]["youngs_modulus"].update(value="210e9"),
     "bodies[2].flexible.material.youngs_modulus.value", "needs a unit"),
])
def test_bad_flexible_input_exits_2_with_file_and_key_and_writes_nothing(one_flexible_rod, tmp_path, change, key,
                                                                         message):
    data = copy.deepcopy(one_flexible_rod[2])
    change(data["bodies"][2]["flexible"])
    f = tmp_path / "bad.yaml"
    f.write_text(yaml.safe_dump(data), encoding="utf-8")
    r = run_modes(str(f), "--out", str(tmp_path / "o"), cwd=tmp_path, cache=tmp_path / "cache")
    assert r.returncode == 2
    assert f"{f}: {key}: " in r.stderr and message in r.stderr, r.stderr
    assert "Traceback" not in r.stderr
    # no result folder and no reduced model built (the cache may hold the units read: not a result)
    assert not (tmp_path / "o").exists() and not list((tmp_path / "cache").rglob("*.npz"))


def test_modes_of_a_pantograph_without_flexible_bodies_is_refused(tmp_path):
    r = run_modes("generic-highspeed-multibody", "--out", str(tmp_path / "o"), cwd=tmp_path, cache=tmp_path / "c")
    assert r.returncode == 2 and "no body is 'kind: flexible'" in r.stderr and not (tmp_path / "o").exists()
