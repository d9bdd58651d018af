"""Statics of the multibody pantograph: flat force over the working height (the cam's job),
exact start state for the dynamics, and the two static methods agreeing."""
import exudyn as exu
import numpy as np
import pytest

from pantocat.config.pantograph import load_pantograph
from pantocat.errors import PantocatError
from pantocat.pantograph import build_pantograph
from pantocat.pantograph.cam import static_contact_force
from pantocat.pantograph.multibody import install_pre_step
from pantocat.studies.static_force import flatness, static_force_curve, write_static_force
from tests.conftest import MODELS

from .wire import add_wire_springs, dynamic_settings
from pantocat.pantograph import mean_contact_force

MB_FILE = MODELS / "pantographs" / "generic-highspeed-multibody.yaml"


@pytest.fixture(scope="module")
def model():
    return load_pantograph(MB_FILE)


def test_static_force_flat_over_working_range(model, tmp_path):
    heights, forces = static_force_curve(model)   # Exudyn statics, strips held at each height
    assert heights[0] == pytest.approx(1.0) and heights[-1] == pytest.approx(2.5)
    print(f"static force {forces.min():.3f}-{forces.max():.3f} N, flatness {flatness(forces):.3f} %")
    assert flatness(forces) < 5.0
    assert np.mean(forces) == pytest.approx(model.static_uplift, rel=0.05)
    summary = write_static_force(model, tmp_path)
    png = tmp_path / "static-force.png"
    assert png.stat().st_size > 5000 and png.read_bytes()[:4] == b"\x89PNG"
    assert len((tmp_path / "static-force.csv").read_text().splitlines()) == 17
    assert summary["flatness_percent"] == pytest.approx(flatness(forces))
    assert (tmp_path / "linkage.png").read_bytes()[:4] == b"\x89PNG"


def test_force_not_flat_without_the_cam_shape(model):
    # the same piston on a constant lever: the force must then vary strongly with height, or the
    # flatness test above would be passing for the wrong reason
    from pantocat.pantograph.cam import design_cam
    from pantocat.pantograph.linkage import Linkage
    cam, link = design_cam(model), Linkage(model)
    torque = model.actuation.nominal_pressure * model.actuation.piston_area * cam.lever(cam.phi_mid)
    f = [link.contact_force_for_torque(link.phi_at_height(h), torque) for h in (1.0, 1.75, 2.5)]
    assert flatness(np.array(f)) > 20.0


def test_virtual_work_and_exudyn_statics_agree(model):
    heights, forces = static_force_curve(model, heights=[1.2, 2.2])
    vw = [static_contact_force(model, h, model.actuation.nominal_pressure) for h in heights]
    np.testing.assert_allclose(forces, vw, rtol=2e-3)


def test_built_state_is_an_equilibrium_at_speed(model):
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    keep: list = []
    speed = 300 / 3.6
    h = build_pantograph(mbs, model, name="p", x0=50.0, speed=speed, head_height=5.3, keep=keep)
    assert [s.coordinate for s in h.strips] == [1, 1]
    assert len({s.node for s in h.strips}) == 2           # two independent strips
    assert h.mean_force == pytest.approx(mean_contact_force(model, speed), rel=0.01)
    assert h.mean_force > mean_contact_force(model, 0.0) + 0.9 * model.aerodynamic_force(speed)
    add_wire_springs(mbs, h, h.static_strip_forces)
    install_pre_step(mbs, [h])
    mbs.Assemble()
    mbs.SolveDynamic(dynamic_settings(0.5, 1e-3))
    for s in h.strips:
        y, v = s.height(mbs)
        assert abs(y - 5.3) < 1e-5 and abs(v) < 1e-4
    assert h.signals["pressure"](mbs) == pytest.approx(model.control.setpoint(speed), rel=1e-6)


def test_strip_height_outside_working_range_refused(model):
    sc = exu.SystemContainer()
    with pytest.raises(PantocatError, match="outside the working range"):
        build_pantograph(sc.AddSystem(), model, name="p", x0=0.0, speed=0.0, head_height=model.roof_height + 2.9,
                         keep=[])


def test_static_force_command_refuses_a_lumped_model(tmp_path):
    from pantocat.errors import ConfigError
    from pantocat.studies.static_force import static_force_command
    path = MODELS / "pantographs" / "benchmark-3mass.yaml"
    with pytest.raises(ConfigError, match="benchmark-3mass.yaml: type: the static force curve needs a multibody"):
        static_force_command(str(path), str(tmp_path))
    assert not list(tmp_path.iterdir())
