"""The flexible pantograph's FRF at the strips against its rigid twin's with its bodies made stiff
(Young's modulus x1000, so every elastic mode lies above 0.5 kHz): what is left is not the bodies'
compliance but how the flexible model is built (the reduced bodies' floating frames and interfaces,
their mass, the joints that hold them out of the plane, the settled start) and how the FRF is taken
(3D rig against the twin's 2D one, window, drive). Within 2 % over 0.5-40 Hz (the issue's figure);
docs/multibody-pantograph.md gives the measured values and why the flexible files at their real
stiffness differ from their twins.

New reduced-model builds (two rods, then cached) and a flexible FRF: the extended tier."""
from dataclasses import replace

import numpy as np
import pytest

from pantocat.config.pantograph import load_pantograph
from pantocat.pantograph.flexible_body import rigid_twin
from pantocat.studies.frf import frf
from tests.conftest import MODELS

pytestmark = pytest.mark.extended

RODS = MODELS / "pantographs" / "generic-highspeed-multibody-flexible-rods.yaml"
FREQUENCIES = np.array([0.5, 1.0, 2.0, 4.07, 5.0, 10.0, 20.0, 40.0])   # Hz


def _stiff(model, factor: float = 1000.0):
    """Every flexible body's Young's modulus times ``factor``."""
    def stiff(b):
        material = replace(b.flexible.material, youngs_modulus=b.flexible.material.youngs_modulus * factor)
        return replace(b, flexible=replace(b.flexible, material=material))
    return replace(model, bodies=tuple(stiff(b) if b.flexible is not None else b for b in model.bodies))


def test_stiff_flexible_rods_give_the_rigid_twin_s_frf_from_half_a_hertz_to_40():
    model = _stiff(load_pantograph(RODS))
    k_flex = frf(model, FREQUENCIES).dynamic_stiffness
    k_twin = frf(rigid_twin(model), FREQUENCIES).dynamic_stiffness
    change = np.abs(k_flex - k_twin) / np.abs(k_twin)
    print("|dK|/|K| (%)", dict(zip(FREQUENCIES.tolist(), (100 * change).round(3).tolist())))
    assert change.max() < 0.02
