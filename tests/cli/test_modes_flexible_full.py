"""``pantocat modes`` on the fully flexible pantograph (frames and tubes, five reduced models): the
reduced masses are the solids' and within 1 % of the rigid file's, and the assembled linkage's
frequencies are bounded from above by its rigid twin's of the same rank (Rayleigh-Ritz: the twin is
the flexible linkage with its modal coordinates held). Five first builds (~2-4 min): extended tier."""
import numpy as np
import pytest

from pantocat.config.pantograph import load_pantograph
from pantocat.studies.modes import modes_command
from tests.conftest import MODELS

pytestmark = pytest.mark.extended

FULL = MODELS / "pantographs" / "generic-highspeed-multibody-flexible-full.yaml"
RIGID = MODELS / "pantographs" / "generic-highspeed-multibody.yaml"


def test_full_variant_masses_and_modes_bounded_by_the_rigid_twin(tmp_path):
    result = modes_command(str(FULL), str(tmp_path / "o"), progress=lambda text: None)
    rigid = load_pantograph(RIGID)
    for body in result["bodies"]:
        print(f"{body['name']}: {body['tetrahedra']} tetrahedra, {body['mass_kg']:.4f} kg (solid "
              f"{body['mass_geometry_kg']:.4f} kg), free-free {np.round(body['free_free_Hz'][:4], 1)} Hz, "
              f"held {np.round(body['interfaces_held_Hz'][:4], 1)} Hz, build {body['build_time_s']:.1f} s")
        assert body["mass_kg"] == pytest.approx(body["mass_geometry_kg"], rel=2e-3)
        assert body["mass_kg"] == pytest.approx(rigid.body(body["name"]).mass, rel=0.01)
    modes = result["pantograph_modes"]
    flexible, twin = np.array(modes["flexible_Hz"]), np.array(modes["rigid_twin_Hz"])
    print(f"pantograph modes: flexible {np.round(flexible, 2)} Hz, rigid twin {np.round(twin, 2)} Hz")
    n = min(len(twin), len(flexible))
    # 1 %: the flexible bodies start undeformed at the twin's equilibrium, not at their own
    assert np.all(flexible[:n] <= twin[:n] * 1.01)
    # the flexible arms bring more modes into 0-40 Hz than the twin has there
    assert np.sum(flexible < 40.0) > np.sum(twin < 40.0)
