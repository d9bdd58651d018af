"""The line linearised about its static state (catenary/linear_line.py), planar and 3D: the static
state is its equilibrium, the planar line holds the configured supports and droppers and is the
fast solver's model, a 3D line without stagger
has the planar line's vertical spectrum, a tensioned wire bends laterally as the closed forms say,
and point forces deflect it as the non-linear ANCF statics do."""
from dataclasses import replace

import exudyn as exu
import numpy as np
import pytest
from scipy.linalg import eigh
from scipy import sparse
from scipy.sparse.linalg import eigsh, splu

from pantocat.catenary.cable3d import SPATIAL
from pantocat.catenary.linear_line import linear_line
from pantocat.catenary.linearised import wire_tangent
from pantocat.catenary.statics import find_static_equilibrium, solve_static, static_settings
from pantocat.config.catenary import LateralLayout, load_catenary
from tests.conftest import MODELS

EN = MODELS / "catenaries" / "en50318-2002.yaml"


def en_line(cw=None, mw=None):
    """The EN 50318 line (10 spans of 60 m), its stagger (+-0.2 m) or the one given per support."""
    m = load_catenary(EN)
    cw = m.lateral.contact_wire if cw is None else tuple(cw)
    return replace(m, lateral=LateralLayout(cw, cw if mw is None else tuple(mw), True))


ZERO = (0.0,) * 11


@pytest.fixture(scope="module")
def planar():
    static = find_static_equilibrium(en_line(ZERO))
    return static, linear_line(static)


@pytest.fixture(scope="module")
def staggered():
    static = find_static_equilibrium(en_line(), dimensions=3)
    return static, linear_line(static)


def spectrum(line, k: int):
    """Lowest k eigenfrequencies (Hz) of the undamped line and each mode's share of kinetic energy
    in the vertical coordinates."""
    w, v = eigsh(line.stiffness.tocsc(), k=k, M=line.mass.tocsc(), sigma=0, which="LM")
    order = np.argsort(w)
    w, v = w[order], v[:, order]
    vertical = np.zeros(line.size, bool)
    for wire in [w for w in ("contact_wire", "messenger_wire") if getattr(line, w) is not None]:
        for c in line.cable.vertical:
            vertical[line.dofs(wire, np.arange(len(getattr(line, wire).nodes)), c)] = True
    mv = line.mass @ v
    share = np.sum((v * mv)[vertical], axis=0) / np.sum(v * mv, axis=0)
    return np.sqrt(w) / (2 * np.pi), share


# -- the static state ------------------------------------------------------------------------------
@pytest.mark.parametrize("which", ["planar", "staggered"])
def test_static_state_is_an_equilibrium_of_the_linear_line(which, request):
    """K q_s - f: f is assembled from gravity, preloads, the ANCF internal force and the droppers'
    static forces, so this is what those forces leave unbalanced (a node's weight is ~6.6 N)."""
    static, line = request.getfixturevalue(which)
    r = line.static_residual()
    print(f"\n{which}: max |K q_s - f| = {np.max(np.abs(r)):.2e} N")
    assert np.max(np.abs(r)) < 1e-3
    # and the droppers' law gives their ANCF static force at q_s
    d = line.droppers
    np.testing.assert_allclose(d.stiffness * d.stretch(line.q_static), d.static_force, rtol=1e-9)
    assert np.min(d.static_force) > 50.0


def test_linear_line_pickles_without_its_exudyn_system(staggered):
    """It holds no Exudyn object, so a cache can keep it."""
    import pickle

    line = staggered[1]
    back = pickle.loads(pickle.dumps(line))
    assert abs(back.stiffness - line.stiffness).max() == 0.0
    np.testing.assert_array_equal(back.droppers.u0, line.droppers.u0)
    assert back.dofs("contact_wire", 3, back.cable.Z) == line.dofs("contact_wire", 3, SPATIAL.Z)


def test_a_dropper_pulled_apart_stretches_by_the_pull_along_its_direction(staggered):
    """u of a dropper grows by n . (moved top - moved bottom): pulling the MW clamp up by 1 mm
    stretches a (nearly vertical) dropper by ~1 mm; moving both clamps together leaves it."""
    line = staggered[1]
    d = line.droppers
    q = line.q_static.copy()
    q[d.top[0, 0]] += 1e-3
    assert d.stretch(q)[0] - d.stretch(line.q_static)[0] == pytest.approx(1e-3 * d.direction[0, 0], rel=1e-12)
    assert d.direction[0, 0] > 0.999
    q[d.bottom[0, :]] += 1e-3
    q[d.top[0, 1]] += 1e-3
    assert d.stretch(q)[0] == pytest.approx(d.stretch(line.q_static)[0], abs=1e-15)


def test_planar_line_holds_the_configured_supports_and_droppers(planar):
    """The springs the line reads back from the built system are the configuration's: a tensioned
    beam does not resist a rigid vertical shift, so K and D times a unit shift of every height are
    the support springs alone (the steady arms' and messenger supports' stiffness and damping,
    nothing elsewhere); each dropper couples the wires by -k and -c of the form-found line."""
    from pantocat.catenary.defects import steady_arm_stiffness

    static, line = planar
    cat, geo = static.model, line.geometry
    shift = np.zeros(line.size)
    for wire in ("contact_wire", "messenger_wire"):
        shift[line.dofs(wire, np.arange(len(getattr(line, wire).nodes)), line.cable.Y)] = 1.0
    for matrix, cw, mw in ((line.stiffness, steady_arm_stiffness(cat), cat.messenger_supports.stiffness),
                           (line.damping, cat.steady_arms.damping, cat.messenger_supports.damping)):
        expected = np.zeros(line.size)
        expected[line.dofs("contact_wire", geo.support_nodes, line.cable.Y)] = cw
        expected[line.dofs("messenger_wire", geo.support_nodes, line.cable.Y)] = mw
        scale = abs(matrix).max()
        np.testing.assert_allclose(matrix @ shift, expected, rtol=1e-9, atol=1e-10 * scale)
    d = line.droppers
    top, bottom = d.top[:, 0], d.bottom[:, 0]
    np.testing.assert_array_equal(d.direction, 1.0)  # planar: straight up, the pendulum term nil
    np.testing.assert_allclose(np.asarray(line.stiffness[top, bottom]).ravel(), -np.asarray(static.form.dropper_stiffness))
    np.testing.assert_allclose(np.asarray(line.damping[top, bottom]).ravel(), -cat.droppers.damping)


def test_the_fast_solvers_planar_model_is_the_line_renumbered(planar):
    """The fast solver assembles its planar model from the line: the same M, D, K, renumbered."""
    from pantocat.config.simulation import load_simulation
    from pantocat.solver.fast.model import LinearModel
    from tests.conftest import STUDIES

    static, line = planar
    cfg = load_simulation(STUDIES / "en50318-300kmh-fast.yaml")
    fast = LinearModel(replace(cfg, catenary=static.model), line, chains=False)
    for mine, theirs in ((line.stiffness, fast.K), (line.mass, fast.M), (line.damping, fast.D)):
        natural = theirs[fast.new][:, fast.new]
        assert abs(mine - natural).max() == 0.0


# -- spectra ---------------------------------------------------------------------------------------
def test_zero_stagger_3d_line_has_the_planar_vertical_spectrum(planar):
    """Without stagger the 3D line's vertical modes are the planar line's (first 30, 1e-6) and its
    other modes are purely lateral."""
    static3 = find_static_equilibrium(en_line(ZERO), dimensions=3)
    f2, _ = spectrum(planar[1], 30)
    f3, share = spectrum(linear_line(static3), 90)
    assert np.all((share > 1 - 1e-9) | (share < 1e-9))  # uncoupled
    vertical = f3[share > 0.5]
    assert len(vertical) >= 30
    print("\nzero stagger: max relative difference", np.max(np.abs(vertical[:30] / f2 - 1)))
    np.testing.assert_allclose(vertical[:30], f2, rtol=1e-6)


@pytest.mark.extended
def test_stagger_lowers_the_vertical_frequencies_by_the_along_track_share_of_the_tension(planar, staggered):
    """With +-0.2 m stagger on 60 m spans the wires run at atan(0.4 / 60) in plan view: the along-track
    tension H = T cos(angle) and the vertical frequencies (~ sqrt(H)) fall by ~1.1e-5."""
    f2, _ = spectrum(planar[1], 30)
    f3, share = spectrum(staggered[1], 90)
    vertical = f3[share > 0.5][:30]
    diff = vertical / f2 - 1
    expected = np.sqrt(np.cos(np.arctan(0.4 / 60.0))) - 1
    print(f"\nstagger: vertical frequency change {diff.min():.3e} .. {diff.max():.3e} (H share: {expected:.3e})")
    assert np.all(np.abs(diff - expected) < 0.2 * abs(expected))


# -- one tensioned wire ----------------------------------------------------------------------------
T, EI, RHO_A, SPAN = 12e3, 195.0, 1.35, 30.0


def straight_wire_3d(n_elements: int):
    """A straight 3D ANCF wire at tension T (its reference strain), x = 0 .. SPAN."""
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    x = np.linspace(0.0, SPAN, n_elements + 1)
    nodes = [SPATIAL.add_node(mbs, (a, 0.0, 0.0), (1.0, 0.0, 0.0)) for a in x]
    props = dict(massPerLength=RHO_A, bendingStiffness=EI, axialStiffness=1.2e7, bendingDamping=0.0,
                 axialDamping=0.0, referenceAxialStrain=-T / 1.2e7)
    elements = [SPATIAL.add_element(mbs, [nodes[i], nodes[i + 1]], SPAN / n_elements, props)
                for i in range(n_elements)]
    mbs.Assemble()
    return SC, mbs, nodes, elements


def test_a_tensioned_3d_wire_bends_laterally_as_a_pinned_tensioned_beam():
    """Lateral modes of the 3D wire model, pinned at both ends: wave speed sqrt(T / rho A) from the
    lowest modes, and omega_n^2 = (n pi / L)^2 T / rho A + (n pi / L)^4 EI / rho A; the vertical
    field has the same modes."""
    SC, mbs, nodes, elements = straight_wire_3d(60)
    n = len(nodes)
    lin = wire_tangent(mbs, nodes, elements, np.zeros(SPATIAL.per_node * n), SPATIAL)
    k = np.arange(1, 11) * np.pi / SPAN
    exact = np.sqrt(k ** 2 * T / RHO_A + k ** 4 * EI / RHO_A) / (2 * np.pi)
    f = {}
    for name, (value, slope) in (("lateral", SPATIAL.lateral), ("vertical", SPATIAL.vertical)):
        dofs = np.array([SPATIAL.index(i, c) for i in range(n) for c in (value, slope)])
        free = dofs[(dofs != SPATIAL.index(0, value)) & (dofs != SPATIAL.index(n - 1, value))]
        K = lin.stiffness.toarray()[np.ix_(free, free)]
        M = lin.mass.toarray()[np.ix_(free, free)]
        f[name] = np.sqrt(eigh(K, M, eigvals_only=True, subset_by_index=[0, 9])) / (2 * np.pi)
    speed = 2 * SPAN * f["lateral"][:3] / np.arange(1, 4)
    print("\nlateral wave speed", np.round(speed, 4), "sqrt(T/m)", round(np.sqrt(T / RHO_A), 4),
          "\nlateral f_n / closed form", np.round(f["lateral"] / exact, 7))
    np.testing.assert_allclose(speed[0], np.sqrt(T / RHO_A), rtol=2e-4)  # EI adds 0.9e-4 at n = 1
    np.testing.assert_allclose(f["lateral"], exact, rtol=1e-4)
    np.testing.assert_allclose(f["lateral"], f["vertical"], rtol=1e-12)
    # the two fields are uncoupled
    lateral = [SPATIAL.index(i, c) for i in range(n) for c in SPATIAL.lateral]
    vertical = [SPATIAL.index(i, c) for i in range(n) for c in SPATIAL.vertical]
    assert abs(lin.stiffness[lateral][:, vertical]).max() == 0.0


def test_trolley_wire_between_registration_arms_has_the_span_string_frequency():
    """The tram trolley line in 3D: its lowest lateral modes (one per span) lie between the 30 m
    span's pinned tensioned beam (the lowest: the arms, 1e6 N/m, hold the wire nearly fixed
    laterally) and its clamped one, f_pinned (1 + 2 / (kappa L)), kappa = sqrt(T / EI)."""
    m = load_catenary(MODELS / "catenaries" / "tram-trolley-30m.yaml")
    line = linear_line(find_static_equilibrium(m, dimensions=3))
    f, share = spectrum(line, 24)
    lateral = f[share < 0.5]
    cw = m.contact_wire
    k = np.pi / 30.0
    exact = np.sqrt(k ** 2 * cw.tension / cw.mass_per_length + k ** 4 * cw.bending_stiffness / cw.mass_per_length) / (2 * np.pi)
    print(f"\ntrolley: lateral modes {np.round(lateral[:8], 4)} Hz, pinned span {exact:.4f} Hz")
    assert len(lateral) >= 8  # one per span
    np.testing.assert_allclose(lateral[0], exact, rtol=1e-3)
    clamped = exact * (1 + 2 / (30.0 * np.sqrt(cw.tension / cw.bending_stiffness)))
    assert np.all((lateral[:8] > exact * (1 - 1e-3)) & (lateral[:8] < clamped))


# -- point forces against the non-linear ANCF statics ----------------------------------------------
def ancf_deflection(static, x: float, force) -> np.ndarray:
    """Displacement (m, vertical and lateral) of the CW at x under a point force (N, vertical and
    lateral) in the non-linear 3D ANCF statics; the static state is restored after."""
    h, mbs = static.handles, static.mbs
    e, s = h.contact_wire.element_at(x)

    def here():
        return np.array(mbs.GetObjectOutputBody(e, exu.OutputVariableType.Position, localPosition=[s, 0, 0],
                                                configuration=exu.ConfigurationType.Current))[1:]
    p0, q0 = here(), mbs.systemData.GetODE2Coordinates()
    mbs.SetMarkerParameter(h.probe_markers[0], 'bodyNumber', e)
    mbs.SetMarkerParameter(h.probe_markers[0], 'localPosition', [s, 0.0, 0.0])
    mbs.SetLoadParameter(h.probe_loads[0], 'loadVector', [0.0, *map(float, force)])
    try:
        solve_static(mbs, static_settings(load_steps=2), f"point force at x = {x} m")
        return here() - p0
    finally:
        mbs.SetLoadParameter(h.probe_loads[0], 'loadVector', [0.0, 0.0, 0.0])
        mbs.systemData.SetODE2Coordinates(q0, configuration=exu.ConfigurationType.Current)


def linear_deflection(line, x: float, force) -> np.ndarray:
    """The same in the linear line (droppers taut: checked)."""
    dq = splu(line.stiffness.tocsc()).solve(line.point_force(x, force))
    assert np.min(line.droppers.stretch(line.q_static + dq)) > 0.0
    return np.array([shape @ dq[dofs] for dofs, shape in (line.interpolation(x, f) for f in line.fields)])


@pytest.mark.parametrize("x", [255.0, 270.0, 300.0])
def test_lateral_and_vertical_point_forces_deflect_the_staggered_line_as_the_ancf_statics(staggered, x):
    """100 N on the CW of the EN line with stagger, at a quarter span, mid-span and a support: the
    lateral deflection under a lateral force (the registration arms, the wires' tension, the
    droppers' pendulum stiffness) and the vertical one under a vertical force (the elasticity)
    within 1 % of the non-linear statics (measured: 0.05-0.15 % and 0.25-0.6 %)."""
    static, line = staggered
    for direction in (0, 1):
        force = np.eye(2)[direction] * 100.0
        ancf, lin = ancf_deflection(static, x, force), linear_deflection(line, x, force)
        print(f"\nx = {x} m, {('vertical', 'lateral')[direction]}: ANCF {ancf[direction] * 1e3:.4f} mm, "
              f"linear {lin[direction] * 1e3:.4f} mm")
        assert lin[direction] == pytest.approx(ancf[direction], rel=1e-2)


def test_inclined_droppers_couple_height_and_lateral_position_as_the_ancf_statics():
    """Messenger on the track centre, CW staggered: the droppers are inclined, and a lateral force
    moves the CW vertically at first order. The part odd in the force of the ANCF response
    ((F) - (-F)) / 2 (the first-order one; the even part is the pendulum's second-order rise) against
    the linear line's, both ways round, within 2 % (measured 0.6 %)."""
    static = find_static_equilibrium(en_line(mw=ZERO), dimensions=3)
    line = linear_line(static)
    x = 255.0  # quarter span: the CW 0.1 m off the centre line
    for direction in (0, 1):
        force = np.eye(2)[direction] * 100.0
        odd = (ancf_deflection(static, x, force) - ancf_deflection(static, x, -force)) / 2
        lin = linear_deflection(line, x, force)
        cross = 1 - direction
        print(f"\n{('vertical', 'lateral')[direction]} force: cross deflection ANCF {odd[cross] * 1e3:.4f} mm, "
              f"linear {lin[cross] * 1e3:.4f} mm")
        assert abs(odd[cross]) > 0.03 * abs(odd[direction])  # a coupling worth the name
        assert lin[cross] == pytest.approx(odd[cross], rel=2e-2)
        assert lin[direction] == pytest.approx(odd[direction], rel=1e-2)


# -- against Exudyn's own tangent of the ANCF line -------------------------------------------------
def ancf_tangent_spectrum(static, k: int):
    """Lowest k eigenfrequencies (Hz) of Exudyn's tangent (stiffness Jacobian, mass matrix) of the
    non-linear ANCF line at its static state, fixed anchors held, and each mode's share of kinetic
    energy along the track, vertically and laterally."""
    mbs = static.mbs
    solver, settings = exu.MainSolverStatic(), static_settings()
    solver.InitializeSolver(mbs, settings)
    n = solver.GetODE2size()
    solver.ComputeMassMatrix(mbs)
    M = np.array(solver.GetSystemMassMatrix())[:n, :n]
    solver.ComputeJacobianODE2RHS(mbs, scalarFactor_ODE2=-1, scalarFactor_ODE2_t=0, scalarFactor_ODE1=0)
    K = np.array(solver.GetSystemJacobian())[:n, :n]
    solver.FinalizeSolver(mbs, settings)
    held = []
    for i in range(mbs.systemData.NumberOfObjects()):
        o = mbs.GetObject(i)
        if o['objectType'] == 'ConnectorCoordinate':
            marker = mbs.GetMarker(o['markerNumbers'][1])
            held.append(mbs.GetNodeODE2Index(marker['nodeNumber']) + marker['coordinate'])
    free = np.setdiff1d(np.arange(n), held)
    Kf, Mf = (sparse.csc_matrix(A[np.ix_(free, free)]) for A in (0.5 * (K + K.T), M))
    w, v = eigsh(Kf, k=k, M=Mf, sigma=0, which="LM")
    order = np.argsort(w)
    w, v = w[order], v[:, order]
    direction = np.full(n, -1)
    axes = (SPATIAL.along, SPATIAL.vertical, SPATIAL.lateral)  # each direction's value and slope
    for wire in (static.handles.contact_wire, static.handles.messenger_wire):
        for node in wire.nodes:
            for axis, field in enumerate(axes):
                direction[mbs.GetNodeODE2Index(node) + np.array(field)] = axis
    energy = v * (Mf @ v)
    share = np.array([np.sum(energy[direction[free] == c], axis=0) for c in range(3)]) / np.sum(energy, axis=0)
    return np.sqrt(w) / (2 * np.pi), share.T


def test_lowest_modes_are_those_of_exudyns_tangent_of_the_ancf_line():
    """Three staggered EN spans (1 m elements): the linear line's 30 lowest modes, vertical and
    lateral, one by one against the modes of Exudyn's own linearisation of the non-linear ANCF line.
    Lateral within 1e-4; vertical within 2e-3: the first vertical mode moves the wires along the
    track too (0.9 % of its kinetic energy in the ANCF line), which the linear line holds."""
    m = en_line()
    m = replace(m, span_lengths=m.span_lengths[:3], dropper_positions=m.dropper_positions[:3],
                presag_at_droppers=m.presag_at_droppers[:3],
                lateral=LateralLayout(m.lateral.contact_wire[:4], m.lateral.contact_wire[:4], True))
    static = find_static_equilibrium(m, element_length=1.0, dimensions=3)
    f, share = spectrum(linear_line(static), 30)
    f_ancf, share_ancf = ancf_tangent_spectrum(static, 30)
    vertical = share > 0.5
    np.testing.assert_array_equal(vertical, share_ancf[:, 1] > 0.5)  # the same kind of mode, one by one
    assert 5 < np.count_nonzero(vertical) < 25
    diff = f / f_ancf - 1
    print("\nlateral: max |f / f_ANCF - 1|", np.max(np.abs(diff[~vertical])),
          "\nvertical:", np.round(diff[vertical], 6))
    assert np.max(np.abs(diff[~vertical])) < 1e-4
    assert np.max(np.abs(diff[vertical])) < 2e-3
