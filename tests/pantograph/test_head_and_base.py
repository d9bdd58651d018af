"""Head suspension force-stroke curve (working zone, stops) and the car-body motion at the base."""
import dataclasses

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np
import pytest

from pantocat.config.multibody import BaseExcitation
from pantocat.config.pantograph import load_pantograph
from pantocat.pantograph import build_pantograph
from pantocat.pantograph.multibody import linkage_static_settings
from tests.conftest import MODELS

from .wire import add_wire_springs, dynamic_settings

MB_FILE = MODELS / "pantographs" / "generic-highspeed-multibody.yaml"


@pytest.fixture(scope="module")
def model():
    return load_pantograph(MB_FILE)


def _strip_force_curve(model, strokes):
    """Frame locked (lower-arm rotation held), both strips pushed to each stroke: force per strip."""
    forces = []
    for u in strokes:
        sc = exu.SystemContainer()
        mbs = sc.AddSystem()
        h = build_pantograph(mbs, model, name="p", x0=0.0, speed=0.0, head_height=5.3, keep=[])
        built = h.built
        arm = built.body_nodes[model.actuation.body]
        q_arm = mbs.GetNodeParameter(arm, "initialCoordinates")[2]
        ground = built.ground_coordinate
        mbs.AddObject(eii.ObjectConnectorCoordinate(
            markerNumbers=[ground, mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=arm, coordinate=2))],
            offset=float(q_arm)))
        holds = [mbs.AddObject(eii.ObjectConnectorCoordinate(markerNumbers=[ground, s.marker], offset=float(u)))
                 for s in h.strips]
        mbs.Assemble()
        ss = linkage_static_settings()
        ss.staticSolver.numberOfLoadSteps = 5
        assert mbs.SolveStatic(ss)
        # static solve: Force is what the hold applies to the strip; the strip pushes with minus that
        forces.append(-mbs.GetObjectOutput(holds[0], exu.OutputVariableType.Force))
    return np.array(forces)


def test_head_suspension_force_stroke_curve(model):
    s = model.strip_bodies[0].suspension
    strokes = np.array([-0.045, -0.02, 0.0, 0.02, 0.045])   # m, strip up +
    f = _strip_force_curve(model, strokes)
    f0 = f[2]
    # working zone: stiffness k0 (force falls as the strip rises: the box extends)
    assert (f[1] - f[3]) / 0.04 == pytest.approx(s.stiffness, rel=0.02)
    # past the lower stop (30 mm) the stop adds its stiffness
    assert f[0] - f0 == pytest.approx(s.stiffness * 0.045 + s.stop_stiffness * (0.045 - s.travel_down), rel=0.03)
    assert f0 - f[4] == pytest.approx(s.stiffness * 0.045 + s.stop_stiffness * (0.045 - s.travel_up), rel=0.03)


def test_car_body_motion_moves_the_base(model):
    m = dataclasses.replace(model, excitation=BaseExcitation(amplitude=0.005, frequency=2.0))
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    h = build_pantograph(mbs, m, name="p", x0=0.0, speed=0.0, head_height=5.3, keep=[])
    add_wire_springs(mbs, h, h.static_strip_forces)
    base = h.built.body_nodes[m.base_name]
    rec = []

    def pre_step(mbs_, t):
        # t (and systemData.GetTime() here) is the end of the coming step; the state is one step older
        rec.append((t - 1e-3, mbs_.GetNodeOutput(base, exu.OutputVariableType.Coordinates)[1]))
        return True

    mbs.SetPreStepUserFunction(pre_step)
    mbs.Assemble()
    mbs.SolveDynamic(dynamic_settings(1.0, 1e-3))
    t, y = np.array(rec).T
    np.testing.assert_allclose(y, 0.005 * np.sin(2 * np.pi * 2.0 * t), atol=1e-6)
    assert np.ptp(y) > 0.009
