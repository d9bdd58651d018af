"""A flexible linkage in 3D: a Craig-Bampton tube (pantograph/flexible_body.py, the 3D body builder
of the multibody pantograph) pinned to the ground at one interface by a revolute joint and carrying
a rigid bar pinned at its other interface: a double pendulum released from the horizontal under
gravity. Its undamped motion keeps its energy (kinetic + gravity + strain); the builder's markers
sit on the interfaces and refuse other points.

The tube is coarse (aluminium, 1 m, 30 x 5 mm; netgen's mesh is set by the wall, ~14 000 tets,
~20 s to build once per test run, cached), 4 fixed-interface modes."""
import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np
import pytest

from pantocat.config.flexible import FlexibleBody, Material
from pantocat.config.multibody import BodyModel
from pantocat.errors import PantocatError
from pantocat.exudyn_settings import quiet_settings
from pantocat.pantograph.flexible_body import flexible_body, rotation_z, strain_energy
from pantocat.pantograph.linkage import GRAVITY

# the tube's finite-element build (~20-30 s on a clean clone) and the 1.5 s run: the extended tier,
# with the other flexible-body models
pytestmark = pytest.mark.extended

TUBE = FlexibleBody("tube", (0.0, 0.0), (1.0, 0.0), 1.0, 0.030, 0.020, Material(70e9, 0.33, 2700.0), 0.015, 4,
                    ("A", "B"), (0.0, 1.0))
ARM = BodyModel("arm", "flexible", TUBE.mass, TUBE.inertia, TUBE.centre_of_mass, TUBE)
BAR_MASS, BAR_LENGTH = 1.5, 0.6     # kg, m: the rigid link pinned at the tube's far end
REVOLUTE_Z = [1, 1, 1, 1, 1, 0]
STEP = 2e-4        # s: ~190 steps per period of the first bending mode of the tube with the bar (~26 Hz)
DURATION = 1.5     # s
SAMPLES = 30


def _linkage():
    """The double pendulum, horizontal along +x from the pin at the origin; returns the system,
    the flexible body's items and the bar's node."""
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    arm = flexible_body(mbs, ARM, np.array([0.5, 0.0, 0.0]), np.eye(3))
    ground = mbs.AddObject(eii.ObjectGround())
    pin = mbs.AddMarker(eii.MarkerBodyRigid(bodyNumber=ground, localPosition=[0.0, 0.0, 0.0]))
    mbs.AddObject(eii.ObjectJointGeneric(markerNumbers=[pin, arm.marker(np.array([0.0, 0.0]), True)],
                                         constrainedAxes=REVOLUTE_Z))
    inertia = BAR_MASS * BAR_LENGTH ** 2 / 12
    bar = mbs.AddNode(eii.NodeRigidBodyEP(referenceCoordinates=[1.0 + BAR_LENGTH / 2, 0, 0, 1, 0, 0, 0]))
    bar_body = mbs.AddObject(eii.ObjectRigidBody(nodeNumber=bar, mass=BAR_MASS, inertia=[1e-4, inertia, inertia, 0, 0, 0]))
    mbs.AddLoad(eii.LoadMassProportional(markerNumber=mbs.AddMarker(eii.MarkerBodyMass(bodyNumber=bar_body)),
                                         loadVector=[0.0, -GRAVITY, 0.0]))
    end = mbs.AddMarker(eii.MarkerBodyRigid(bodyNumber=bar_body, localPosition=[-BAR_LENGTH / 2, 0.0, 0.0]))
    mbs.AddObject(eii.ObjectJointGeneric(markerNumbers=[arm.marker(np.array([1.0, 0.0]), True), end],
                                         constrainedAxes=REVOLUTE_Z))
    mbs.Assemble()
    return sc, mbs, arm, bar


def _energy(mbs, arm, bar) -> tuple[float, float, float]:
    """J: kinetic 1/2 v^T M(q) v (Exudyn's system mass matrix at the state set as the initial one),
    potential of gravity above the hanging rest (the deformed tube's centre of mass: the FFRF mass
    integrals) and the tube's strain energy."""
    solver, ss = exu.MainSolverStatic(), quiet_settings()
    solver.InitializeSolver(mbs, ss)
    solver.ComputeMassMatrix(mbs)
    v = np.asarray(mbs.systemData.GetODE2Coordinates_t())
    mass = np.asarray(solver.GetSystemMassMatrix())[:len(v), :len(v)]
    solver.FinalizeSolver(mbs, ss)
    y_arm = arm.items.centre_of_mass()[1]
    y_bar = mbs.GetNodeOutput(bar, exu.OutputVariableType.Position)[1]
    rest = TUBE.mass * 0.5 * TUBE.length + BAR_MASS * (TUBE.length + BAR_LENGTH / 2)   # kg m below the pin
    potential = GRAVITY * (TUBE.mass * y_arm + BAR_MASS * y_bar + rest)
    return 0.5 * float(v @ mass @ v), float(potential), strain_energy(mbs, arm.items)


def _run(spectral_radius: float) -> np.ndarray:
    """Integrate the free motion; the energy terms at SAMPLES + 1 instants (rows: t, kinetic,
    potential, strain)."""
    sc, mbs, arm, bar = _linkage()
    ss = quiet_settings()
    ss.timeIntegration.generalizedAlpha.spectralRadius = spectral_radius
    ss.linearSolver.solverType = exu.LinearSolverType.EigenSparse
    ss.timeIntegration.endTime = DURATION      # the solver takes its step size from these
    ss.timeIntegration.numberOfSteps = int(round(DURATION / STEP))
    solver = exu.MainSolverImplicitSecondOrder()
    solver.InitializeSolver(mbs, ss)
    chunk = int(round(DURATION / STEP)) // SAMPLES
    states = []
    for k in range(SAMPLES + 1):
        sd = mbs.systemData
        states.append((k * chunk * STEP, sd.GetODE2Coordinates(), sd.GetODE2Coordinates_t(), sd.GetAECoordinates()))
        if k < SAMPLES:
            solver.it.startTime, solver.it.endTime, solver.it.numberOfSteps = k * chunk * STEP, (k + 1) * chunk * STEP, chunk
            solver.SolveSteps(mbs, ss)
    solver.FinalizeSolver(mbs, ss)
    rows = []
    for t, q, v, ae in states:
        mbs.systemData.SetODE2Coordinates(q, configuration=exu.ConfigurationType.Initial)
        mbs.systemData.SetODE2Coordinates_t(v, configuration=exu.ConfigurationType.Initial)
        mbs.systemData.SetAECoordinates(ae, configuration=exu.ConfigurationType.Initial)
        rows.append((t, *_energy(mbs, arm, bar)))
    return np.array(rows)


@pytest.fixture(scope="module")
def trapezoidal():
    return _run(1.0)


def test_undamped_flexible_linkage_keeps_its_energy_within_0p1_percent_over_1p5_s(trapezoidal):
    t, kinetic, potential, strain = trapezoidal.T
    total = kinetic + potential + strain
    drift = np.abs(total / total[0] - 1).max()
    print(f"E0 {total[0]:.4f} J, largest drift over {t[-1]:.2f} s: {100 * drift:.4f} %; largest strain energy "
          f"{strain.max():.3g} J, kinetic {kinetic.max():.3g} J")
    assert t[-1] == pytest.approx(DURATION, rel=1e-3)
    assert kinetic.max() > 0.5 * total[0]     # it swings: most of the drop turns into motion
    assert strain.max() > 0                   # and the tube bends
    assert drift < 1e-3


def test_markers_sit_on_interfaces_and_refuse_other_points():
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    arm = flexible_body(mbs, ARM, np.array([1.0, 2.0, 0.0]), rotation_z(0.3))
    mbs.AddObject(eii.ObjectGround())
    markers = [arm.marker(np.array(p), True) for p in ([0.0, 0.0], [1.0, 0.0])]
    with pytest.raises(PantocatError, match="interfaces are A, B"):
        arm.marker(np.array([0.5, 0.0]), False)
    mbs.Assemble()
    # the markers are where the drawing-pose points go under the pose: centre of mass to (1, 2),
    # turned by 0.3 rad about z
    for k, p in zip(markers, ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0])):
        expected = np.array([1.0, 2.0, 0.0]) + rotation_z(0.3) @ (np.array(p) - np.array([0.5, 0.0, 0.0]))
        got = mbs.GetMarkerOutput(k, exu.OutputVariableType.Position)
        assert got == pytest.approx(expected, abs=1e-9)


def test_an_interface_moves_rigidly_so_a_few_of_its_nodes_carry_the_joint():
    """The joint markers read MARKER_NODES of an interface's nodes (flexible_body.spread_nodes):
    every column of the reduced basis moves an interface's nodes as one rigid body (RBE2), and a
    deformed body's marker on the few nodes sits where the marker on all of them does."""
    from pantocat.pantograph.flexible_body import MARKER_NODES, exact_weights, spread_nodes
    from pantocat.pantograph.reduced_body import reduced_model

    model = reduced_model(TUBE)
    for nodes in model.interface_nodes:
        r = model.nodes[nodes] - model.nodes[nodes].mean(axis=0)
        rigid = np.hstack([np.tile(np.eye(3), (len(nodes), 1)),
                           np.vstack([np.array([[0, z, -y], [-z, 0, x], [y, -x, 0]]) for x, y, z in r])])
        u = model.basis.reshape(len(model.nodes), 3, -1)[nodes].reshape(3 * len(nodes), -1)
        fit = np.linalg.lstsq(rigid, u, rcond=None)[0]
        assert np.abs(rigid @ fit - u).max() <= 1e-9 * max(np.abs(u).max(), 1.0)
        picked = spread_nodes(model.nodes, nodes, MARKER_NODES)
        assert len(picked) == min(MARKER_NODES, len(nodes)) < len(nodes)
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    arm = flexible_body(mbs, ARM, np.array([0.5, 0.0, 0.0]), np.eye(3))
    few = arm.marker(np.array([1.0, 0.0]), False)
    nodes = model.interface_nodes[1]
    every = mbs.AddMarker(eii.MarkerSuperElementPosition(
        bodyNumber=arm.items.obj, meshNodeNumbers=[int(n) for n in nodes],
        weightingFactors=[float(w) for w in exact_weights(model.nodes[nodes], arm.items.interface_point(1))]))
    mbs.Assemble()
    q = np.asarray(mbs.GetNodeOutput(arm.items.modal_node, exu.OutputVariableType.Coordinates), float)
    deformed = np.random.default_rng(1).normal(scale=1e-3, size=q.shape)
    mbs.systemData.SetODE2Coordinates(np.r_[mbs.systemData.GetODE2Coordinates()[:-len(q)], deformed])
    a, b = (np.asarray(mbs.GetMarkerOutput(k, exu.OutputVariableType.Position)) for k in (few, every))
    assert np.linalg.norm(a - np.array([1.0, 0.0, 0.0])) > 1e-5   # the body is deformed there
    assert a == pytest.approx(b, abs=1e-12)
