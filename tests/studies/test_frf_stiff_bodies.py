"""The flexible pantograph's FRF at the strips against its rigid twin's with its bodies made stiff
(Young's modulus x1000: every elastic mode above 0.5 kHz). What is left is not the bodies'
compliance but how the flexible model is built (the reduced bodies' floating frames and interfaces,
their mass, the joints that hold them out of the plane, the settled start) and how its FRF is taken
(3D rig against the twin's 2D one, window, drive): within 2 % over 0.5-40 Hz (the issue's figure;
measured: rods 0.002 %, partial 0.011 %).
docs/multibody-pantograph.md gives the values and what this says about the flexible files at their
real stiffness.

E x1000 without new finite-element builds: a homogeneous linear-elastic body's stiffness matrix is
proportional to E and its Craig-Bampton basis (static interface modes K_ii^-1 K_ib, fixed-interface
mode shapes) does not depend on it, so the reduced model of E x1000 is the cached one with K_r, its
eigenvalues and Exudyn's reduced stiffness x1000. Checked against real E x1000 builds of the rods
file (measured, not asserted here: |K| 16 140.3 / 221 527.5 N/m at 4.07 / 40 Hz from the builds).

The rods and partial files' reduced models (built by the other extended tests of the run) and two
flexible FRFs: the extended tier."""
from dataclasses import replace

import numpy as np
import pytest

from pantocat.config.pantograph import load_pantograph
from pantocat.pantograph import flexible_body
from pantocat.pantograph.flexible_body import rigid_twin
from pantocat.studies.frf import frf
from tests.conftest import MODELS

pytestmark = pytest.mark.extended

FREQUENCIES = np.array([0.5, 2.3, 4.07, 10.5, 40.0])   # Hz: below, at and above the strips-held peak
FACTOR = 1000.0


def _stiffer(reduced_model, factor: float):
    """``reduced_model`` of the body with its Young's modulus times ``factor`` (see the docstring)."""
    def stiff(flex):
        m = reduced_model(flex)
        ffrf = dict(m.ffrf, stiffnessMatrixReduced=m.ffrf["stiffnessMatrixReduced"] * factor)
        return replace(m, stiffness=m.stiffness * factor, held_eigenvalues=m.held_eigenvalues * factor, ffrf=ffrf)
    return stiff


@pytest.mark.parametrize("name", ["rods", "partial"])
def test_stiff_flexible_bodies_give_the_rigid_twin_s_frf_from_half_a_hertz_to_40(name, monkeypatch):
    model = load_pantograph(MODELS / "pantographs" / f"generic-highspeed-multibody-flexible-{name}.yaml")
    k_twin = frf(rigid_twin(model), FREQUENCIES).dynamic_stiffness
    monkeypatch.setattr(flexible_body, "reduced_model", _stiffer(flexible_body.reduced_model, FACTOR))
    k_flex = frf(model, FREQUENCIES).dynamic_stiffness
    change = np.abs(k_flex - k_twin) / np.abs(k_twin)
    print(name, "|K| stiff", np.abs(k_flex).round(1).tolist(), "|dK|/|K| %", (100 * change).round(3).tolist())
    assert change.max() < 0.02
