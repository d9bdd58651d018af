"""A flexible tube as the pantograph's rods are held: its axial and lateral stiffness in Exudyn
(pantograph/flexible_body.py, issue 12's tie rod).

- Clamped at one end, loaded at the other (static): tip displacement F L / EA along the axis and
  the Timoshenko cantilever's P L^3 / 3EI + P L / kGA across it. The clamp's ground frame is turned
  like the tube: a clamp whose frames disagree turns the body until they agree.
- Pinned at one end and sliding along its axis at the other (the tie rod between its eyes),
  pulled with 1.5 x 3 EI / L^2, under gravity (dynamic, numerically damped): it keeps its length
  plus F L / EA. Linear floating-frame modes relative to a frame clamped to the first interface
  cannot: a pin there leaves the frame free to turn away from the chord, the cantilever deflection
  that puts the far end back on the chord lengthens it by w^2 / 2L, and a tension above 3 EI / L^2
  (the cantilever's lateral stiffness times L) pays for that bending. The tie rod of the generic
  pantograph carries ~2.87 kN against its 2.85 kN; its chord then stretched by millimetres and the
  strip FRF lost the lower arm at 2-5 Hz.

The tube is the coarse one of test_flexible_linkage.py (aluminium, 1 m, 30 x 5 mm, 4 modes; one
cached build per test run)."""
import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np
import pytest

from pantocat.config.flexible import FlexibleBody, Material
from pantocat.config.multibody import BodyModel
from pantocat.exudyn_settings import quiet_settings
from pantocat.pantograph.flexible_body import flexible_body, rotation_z
from pantocat.pantograph.linkage import GRAVITY
from pantocat.pantograph.reduced_body import RIGID, reduced_model
from tests.pantograph import timoshenko

# the tube's finite-element build (~30 s on a clean clone): the extended tier, with the other
# flexible-body models
pytestmark = pytest.mark.extended

TUBE = FlexibleBody("tube", (0.0, 0.0), (1.0, 0.0), 1.0, 0.030, 0.020, Material(70e9, 0.33, 2700.0), 0.015, 4,
                    ("A", "B"), (0.0, 1.0))
ROD = BodyModel("rod", "flexible", TUBE.mass, TUBE.inertia, TUBE.centre_of_mass, TUBE)
ANGLE = 0.47          # rad: the rod turned in the plane about its first end (the tie rod's slope)
BEAM = timoshenko.tube(1.0, 0.030, 0.020, 70e9, 0.33, 2700.0)
EA = 70e9 * np.pi * (0.015 ** 2 - 0.010 ** 2)


def _rod(gravity: float):
    """The rod from the origin along ANGLE; its end markers and a ground body."""
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    rot = rotation_z(ANGLE)
    rod = flexible_body(mbs, ROD, rot @ np.array([0.5, 0.0, 0.0]), rot, gravity=gravity)
    ground = mbs.AddObject(eii.ObjectGround())
    return sc, mbs, rod, ground, rot


def _ground_marker(mbs, ground, point, rot):
    """A ground frame at ``point`` turned like the rod: a joint's axes are marker 0's, and a
    constrained rotation holds the two frames aligned (a clamp whose frames disagree turns the
    body until they agree)."""
    return mbs.AddMarker(eii.MarkerBodyRigid(bodyNumber=ground, localHT=exu.HT(rotation=rot, translation=point)))


@pytest.mark.parametrize("direction", ["axial", "lateral"])
def test_a_clamped_rod_has_the_stiffness_of_a_bar_and_a_timoshenko_cantilever(direction):
    force = {"axial": 1000.0, "lateral": 10.0}[direction]   # N
    sc, mbs, rod, ground, rot = _rod(0.0)
    mbs.AddObject(eii.ObjectJointGeneric(markerNumbers=[_ground_marker(mbs, ground, np.zeros(3), rot), rod.marker(np.zeros(2), True)],
                                         constrainedAxes=[1] * 6))
    local = np.array([1.0, 0.0, 0.0]) if direction == "axial" else np.array([0.0, 1.0, 0.0])
    tip = rod.marker(np.array([1.0, 0.0]))
    mbs.AddLoad(eii.LoadForceVector(markerNumber=tip, loadVector=[float(v) for v in force * rot @ local]))
    sensor = mbs.AddSensor(eii.SensorMarker(markerNumber=tip, outputVariableType=exu.OutputVariableType.Position,
                                            storeInternal=True))
    mbs.Assemble()
    assert mbs.SolveStatic(quiet_settings())
    moved = rot.T @ (np.asarray(mbs.GetSensorValues(sensor)) - rot @ np.array([1.0, 0.0, 0.0]))
    expected = force / EA if direction == "axial" else timoshenko.tip_deflection(BEAM, force)
    along = moved[0] if direction == "axial" else moved[1]
    print(f"{direction}: {along:.6e} m against {expected:.6e} m")
    assert along == pytest.approx(expected, rel=0.02)


def test_a_pinned_rod_in_tension_keeps_its_length():
    """Tension 1.5 x 3 EI / L^2 (10 kN, 3.6e-4 m of stretch): pinned about z at the first end, the
    far end sliding along the axis, the load applied at rest and the axial transient damped out
    (rho_inf = 0, 1 ms steps against ~1.3 kHz); gravity gives the rod its sag."""
    cap = 3 * BEAM.EI / BEAM.length ** 2
    force = 1.5 * cap
    sc, mbs, rod, ground, rot = _rod(GRAVITY)
    mbs.AddObject(eii.ObjectJointGeneric(markerNumbers=[_ground_marker(mbs, ground, np.zeros(3), rot), rod.marker(np.zeros(2), True)],
                                         constrainedAxes=[1, 1, 1, 1, 1, 0]))
    far = rot @ np.array([1.0, 0.0, 0.0])
    mbs.AddObject(eii.ObjectJointGeneric(markerNumbers=[_ground_marker(mbs, ground, far, rot), rod.marker(np.array([1.0, 0.0]), True)],
                                         constrainedAxes=[0, 1, 1, 1, 1, 0]))
    tip = rod.marker(np.array([1.0, 0.0]))
    mbs.AddLoad(eii.LoadForceVector(markerNumber=tip, loadVector=[float(v) for v in force * rot[:, 0]]))
    sensor = mbs.AddSensor(eii.SensorMarker(markerNumber=tip, outputVariableType=exu.OutputVariableType.Position,
                                            storeInternal=True))
    mbs.Assemble()
    ss = quiet_settings()
    ss.timeIntegration.endTime = 0.5
    ss.timeIntegration.numberOfSteps = 500
    ss.timeIntegration.generalizedAlpha.spectralRadius = 0.0
    ss.solution.sensors.writePeriod = 1e-3
    try:
        mbs.SolveDynamic(ss)
    except Exception as err:   # Newton's failure when the rod runs away
        pytest.fail(f"the pinned rod in tension did not hold: {err}")
    data = mbs.GetSensorStoredData(sensor)
    stretch = (data[data[:, 0] >= 0.4, 1:] - far) @ rot[:, 0]
    expected = force / EA
    print(f"tension {force:.0f} N (3EI/L^2 = {cap:.0f} N): stretch {stretch.mean():.4e} m against FL/EA {expected:.4e} m")
    assert stretch.mean() == pytest.approx(expected, rel=0.02)


def test_the_floating_frame_is_the_chord_frame():
    """Every modal column of the floating-frame body leaves the first interface's point in place and
    the last one's on the frame's x axis (and the first interface untwisted); a rigid motion has no
    modal part."""
    model = reduced_model(TUBE)
    cols = model.frame_columns
    assert len(cols) == model.basis.shape[1] - RIGID
    u = model.basis[:, cols].reshape(-1, 3, len(cols))
    first, last = (u[s].mean(axis=0) for s in (model.interface_nodes[0], model.interface_nodes[-1]))
    scale = np.abs(u).max()
    assert np.abs(first).max() < 1e-9 * scale
    assert np.abs(last[1:]).max() < 1e-9 * scale
    assert np.abs(last[0]).max() > 0.1 * scale      # the stretch is a modal coordinate
    rigid = model.rigid_motion(np.array([1e-3, -2e-3, 3e-3]), np.array([0.01, -0.02, 0.03]))
    assert np.abs(model.frame_part(rigid)).max() < 1e-12
