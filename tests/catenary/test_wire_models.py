"""The point on a wire that the contact uses, and the tensioned-beam wire model for dynamics."""
import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np
import pytest
from scipy.linalg import eigh

from pantocat.catenary.handles import WireHandles
from pantocat.catenary.linearised import wire_tangent
from pantocat.catenary.statics import solve_static, static_settings
from pantocat.catenary.wire_point import WirePoint

T, EA, EI, RHO_A, SPAN = 12e3, 1.2e7, 195.0, 1.35, 30.0


def straight_wire(n_elements: int, tension: float = T, slope: float = 0.0):
    """A straight pre-tensioned ANCF wire from x = 0 to SPAN (rising by ``slope`` per m)."""
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    x = np.linspace(0.0, SPAN, n_elements + 1)
    y = slope * x
    c = 1.0 / np.hypot(1.0, slope)
    nodes = [mbs.AddNode(eii.NodePoint2DSlope1(referenceCoordinates=[float(a), float(b), c, slope * c]))
             for a, b in zip(x, y)]
    L = SPAN / n_elements * np.hypot(1.0, slope)
    elements = [mbs.AddObject(eii.ObjectANCFCable2D(nodeNumbers=[nodes[i], nodes[i + 1]], length=L,
                                                    massPerLength=RHO_A, bendingStiffness=EI, axialStiffness=EA,
                                                    bendingDamping=0.01 * EI, referenceAxialStrain=-tension / EA))
                for i in range(n_elements)]
    return SC, mbs, WireHandles("w", nodes, elements, x, 0.0, y)


def test_wire_point_is_the_cable_element_kinematics():
    """Height, vertical velocity and slope from the two nodes equal what the cable element reports."""
    SC, mbs, wire = straight_wire(6, slope=0.05)
    rng = np.random.default_rng(1)
    point = WirePoint(mbs, wire, 0.0)
    mbs.Assemble()
    n = mbs.systemData.ODE2Size()
    mbs.systemData.SetODE2Coordinates(list(1e-2 * rng.standard_normal(n)), configuration=exu.ConfigurationType.Current)
    mbs.systemData.SetODE2Coordinates_t(list(rng.standard_normal(n)), configuration=exu.ConfigurationType.Current)
    for x in (0.0, 3.1, 7.77, 14.9, 29.99):
        point.place(mbs, x)
        e, s = wire.element_at(x)
        lp = [s, 0.0, 0.0]
        r = mbs.GetObjectOutputBody(e, exu.OutputVariableType.Position, localPosition=lp)
        v = mbs.GetObjectOutputBody(e, exu.OutputVariableType.Velocity, localPosition=lp)
        d = mbs.GetObjectOutputBody(e, exu.OutputVariableType.Director1, localPosition=lp)
        y, vy, slope = point.kinematics(mbs, slope=True)
        assert y == pytest.approx(r[1], abs=1e-12) and vy == pytest.approx(v[1], abs=1e-12)
        assert slope == pytest.approx(d[1] / d[0], rel=1e-10)


def test_wire_point_load_is_the_consistent_point_load():
    """A force through the point's nodal loads deflects the wire exactly like a point load on the element."""
    deflections = []
    for kind in ("wire_point", "element_marker"):
        SC, mbs, wire = straight_wire(5)
        ground = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=mbs.AddNode(eii.NodePointGround()), coordinate=0))
        for node in (wire.nodes[0], wire.nodes[-1]):
            for c in (0, 1):
                m = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=node, coordinate=c))
                mbs.AddObject(eii.CoordinateConstraint(markerNumbers=[ground, m]))
        x = 13.3  # inside an element, not on a node
        if kind == "wire_point":
            WirePoint(mbs, wire, x, force=lambda mbs_: (0.0, 500.0))
        else:
            e, s = wire.element_at(x)
            mk = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=e, localPosition=[s, 0.0, 0.0]))
            mbs.AddLoad(eii.LoadForceVector(markerNumber=mk, loadVector=[0.0, 500.0, 0.0]))
        mbs.Assemble()
        solve_static(mbs, static_settings(load_steps=2), "point load")
        deflections.append(np.asarray(mbs.systemData.GetODE2Coordinates()))
    assert np.max(np.abs(deflections[0])) > 1e-3  # the load did something
    np.testing.assert_allclose(deflections[0], deflections[1], atol=1e-10)


def test_tensioned_beam_frequencies_are_those_of_a_pinned_tensioned_beam():
    """Natural frequencies of the linear model of a straight wire, pinned at both ends, against
    omega_n^2 = (n pi / L)^2 T / rho A + (n pi / L)^4 EI / rho A; the tension comes from the ANCF state."""
    SC, mbs, wire = straight_wire(60)
    mbs.Assemble()
    q = np.zeros(4 * len(wire.nodes))
    lin = wire_tangent(mbs, wire.nodes, wire.elements, q)
    y = np.array([4 * i + c for i in range(len(wire.nodes)) for c in (1, 3)])
    free = y[(y != 1) & (y != 4 * (len(wire.nodes) - 1) + 1)]  # pinned: the end heights are held
    K = lin.stiffness.toarray()[np.ix_(free, free)]
    M = lin.mass.toarray()[np.ix_(free, free)]
    f = np.sqrt(eigh(K, M, eigvals_only=True, subset_by_index=[0, 9])) / (2 * np.pi)
    k = np.arange(1, 11) * np.pi / SPAN
    exact = np.sqrt(k ** 2 * T / RHO_A + k ** 4 * EI / RHO_A) / (2 * np.pi)
    print("\nf_n model / closed form:", np.round(f / exact, 6))
    np.testing.assert_allclose(f, exact, rtol=1e-4)
    assert abs(f[0] - np.sqrt(T / RHO_A) / (2 * SPAN)) / f[0] > 1e-5  # the bending term is in there


def test_internal_force_from_pieces_equals_the_whole_wire():
    """The static internal force is evaluated in pieces of 64 elements; they must add up to the
    force of the whole wire (here 150 elements, in a stretched and bent state)."""
    SC, mbs, wire = straight_wire(150)
    mbs.Assemble()
    rng = np.random.default_rng(3)
    q = 1e-3 * rng.standard_normal(4 * len(wire.nodes))
    lin = wire_tangent(mbs, wire.nodes, wire.elements, q)
    mbs.systemData.SetODE2Coordinates(list(q), configuration=exu.ConfigurationType.Initial)
    s = exu.MainSolverStatic()
    s.InitializeSolver(mbs, exu.SimulationSettings())
    s.ComputeODE2RHS(mbs)
    whole = -np.asarray(s.GetSystemResidual())
    assert np.max(np.abs(whole)) > 0.5 * T  # the end nodes carry the tension
    np.testing.assert_allclose(lin.internal_force, whole, atol=1e-9 * T)
