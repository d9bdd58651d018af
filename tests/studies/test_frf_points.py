"""Dynamic impedance at a named point (pantocat/studies/frf_points.py): the strips, the knee, the
upper arm and any point of a pantograph file, the three points of the impedance procedure.

- A lumped chain, analytic: the driving-point stiffness at its head, 1 / (Z^-1)_00, is the strips'
  FRF that ``frf_lumped`` condenses onto the head (Schur complement): two computations, one value.
- The rigid multibody pantograph driven at its knee at 40 Hz, far above its modes (linkage 0.34 Hz,
  strips 7-8 Hz): -Re K / w^2 is the linkage's effective mass at the knee, sum m v^2 + I w^2 over
  the knee's vertical velocity squared (the kinematic linkage's poses, differentiated), plus what the
  strips on their spring boxes add (each strip on its box as a 2-mass chain seen from the bow);
  and K does not depend on the drive spring (1e7 or 1e8 N/m) since it is F over the point's own
  measured motion.
- An unknown point name: one message naming the file and key, exit 2."""
import numpy as np
import pytest

from pantocat.config.pantograph import load_pantograph
from pantocat.errors import ConfigError
from pantocat.pantograph.linkage import Linkage
from pantocat.studies.frf import frf_lumped
from pantocat.studies.frf_points import frf_at
from tests.conftest import MODELS, run_cli

RIGID = MODELS / "pantographs" / "generic-highspeed-multibody.yaml"
LUMPED = MODELS / "pantographs" / "benchmark-3mass.yaml"


def test_a_lumped_chain_driven_at_its_head_has_the_strips_frf():
    model = load_pantograph(LUMPED)
    f = np.geomspace(0.5, 40.0, 9)
    k_head = frf_at(model, "head", f).dynamic_stiffness
    assert np.allclose(k_head, frf_lumped(model, f).dynamic_stiffness, rtol=1e-10)
    assert np.allclose(frf_at(model, "strips", f).dynamic_stiffness, k_head, rtol=1e-10)


def _knee_effective_mass(model) -> tuple[float, float]:
    """kg: the linkage's bodies' effective mass at the knee's vertical motion, and the squared
    ratio of the strip seats' vertical motion to the knee's (both strips alike)."""
    link = Linkage(model)
    phi, eps = link.phi_at_height(model.nominal_working_height), 1e-6
    q = [link.pose(phi + s * eps).q for s in (-1, 1)]
    dq = (q[1] - q[0]) / (2 * eps)
    knee = [link.body_point(x, "upper_arm", model.point_map["K"])[1] for x in q]
    seat = [link.body_point(x, model.head_body, model.point_map["SF"])[1] for x in q]
    dk, ds = (knee[1] - knee[0]) / (2 * eps), (seat[1] - seat[0]) / (2 * eps)
    energy = sum(b.mass * (dq[i, 0] ** 2 + dq[i, 1] ** 2) + b.inertia * dq[i, 2] ** 2 for i, b in enumerate(model.bodies))
    return energy / dk ** 2, (ds / dk) ** 2


@pytest.fixture(scope="module")
def knee_40hz():
    model = load_pantograph(RIGID)
    f = np.array([40.0])
    return model, {k: frf_at(model, "knee", f, drive_stiffness=k, settle_time=0.3).dynamic_stiffness[0] for k in (1e7, 1e8)}


def test_the_knee_at_40_hz_is_the_linkage_s_effective_mass_at_the_knee(knee_40hz):
    model, k = knee_40hz
    w = 2 * np.pi * 40.0
    mass, seat_ratio = _knee_effective_mass(model)
    strips = 0j
    for s in model.strip_bodies:   # a strip on its spring box, as seen from the bow
        z = s.suspension.stiffness + 1j * w * s.suspension.damping
        strips += z * (-w ** 2 * s.mass) / (z - w ** 2 * s.mass) * seat_ratio
    expected = -w ** 2 * mass + strips.real
    print(f"K(40 Hz) at the knee {k[1e8]:.0f} N/m; -w^2 m_eff {-w ** 2 * mass:.0f} (m_eff {mass:.2f} kg), "
          f"strips {strips.real:+.0f} N/m")
    assert k[1e8].real == pytest.approx(expected, rel=0.01)


def test_the_point_frf_does_not_depend_on_the_drive_spring(knee_40hz):
    _, k = knee_40hz
    assert abs(k[1e7] - k[1e8]) / abs(k[1e8]) < 0.005


@pytest.mark.parametrize("model, key", [(RIGID, "points"), (LUMPED, "masses")])
def test_an_unknown_point_is_refused_naming_file_and_key(model, key):
    with pytest.raises(ConfigError) as exc:
        frf_at(load_pantograph(model), "elbow", np.array([1.0]))
    assert model.name in str(exc.value) and f"{key}:" in str(exc.value) and "elbow" in str(exc.value)


def test_pantocat_frf_at_an_unknown_point_exits_2_with_file_and_key(tmp_path):
    r = run_cli("frf", str(RIGID), "--point", "elbow", "--out", str(tmp_path / "out"), cwd=tmp_path)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert RIGID.name in r.stderr and "points:" in r.stderr and "elbow" in r.stderr
    assert not (tmp_path / "out").exists()
