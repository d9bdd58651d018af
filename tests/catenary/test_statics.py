"""Statics against closed forms, form-finding accuracy and mesh convergence."""
import numpy as np
import pytest
from scipy.optimize import brentq

from pantocat.catenary.form_finding import string_sag_under_point_loads
from pantocat.catenary.statics import find_static_equilibrium
from pantocat.config.catenary import load_catenary, read_catenary
from tests.conftest import MODELS

G = 9.81


def p(value, label="assumed"):
    return {"value": value, "provenance": label}


def single_wire(left="fixed_anchor", right="fixed_anchor", span="60 m", spans=1, tension="20 kN",
                ea="1e8 N", ei="1 N*m**2", element="1 m", support="1e9 N/m") -> dict:
    return {
        "name": "test wire", "type": "trolley",
        "spans": {"count": spans, "length": p(span)},
        "contact_wire": {"mass_per_length": p("1.35 kg/m"), "tension": p(tension), "axial_stiffness": p(ea),
                         "bending_stiffness": p(ei), "axial_damping": p("0 N*s"),
                         "bending_damping": p("0 N*m**2*s"), "tensioning": {"left": left, "right": right}},
        "steady_arms": {"stiffness": p(support), "damping": p("0 N*s/m"), "mass": p("0 kg")},
        "mesh": {"element_length": element},
    }


def midspan_sag(sol, span=0):
    geo = sol.geometry
    x_mid = geo.support_x[span] + sol.model.span_lengths[span] / 2
    i = int(np.argmin(np.abs(geo.node_x - x_mid)))
    return -sol.wire_dy("contact_wire")[i]


def test_balance_weight_wire_sags_as_parabola_and_keeps_its_tension():
    sol = find_static_equilibrium(read_catenary(single_wire(right="balance_weight"), "wire.yaml"))
    w, L, T = 1.35 * G, 60.0, 20e3
    assert midspan_sag(sol) == pytest.approx(w * L ** 2 / (8 * T), rel=5e-3)
    for x in (1.0, 15.0, 30.0, 59.0):
        # axial force = horizontal tension / cos(slope); the slope is at most wL/2T = 0.02
        assert sol.contact_wire_tension(x) == pytest.approx(T, rel=5e-3)


def test_point_load_on_wire_between_fixed_anchors_matches_extensible_string():
    """Tension is the installed (sagged) tension. A 500 N point load stretches the anchored wire,
    which raises its tension: closed form of the extensible string (arc excess 1/2 int y'^2)."""
    sol = find_static_equilibrium(read_catenary(single_wire(element="0.25 m"), "wire.yaml"))
    w, L, T, EA, P = 1.35 * G, 60.0, 20e3, 1e8, 500.0
    assert midspan_sag(sol) == pytest.approx(w * L ** 2 / (8 * T), rel=5e-3)
    excess = lambda H, P: (w ** 2 * L ** 3 / 12 + P * w * L ** 2 / 4 + P ** 2 * L / 4) / (2 * H ** 2)
    H = brentq(lambda H: H - T - EA * (excess(H, P) - excess(T, 0.0)) / L, T, 10 * T)
    deflection = (w * L ** 2 / 8 + P * L / 4) / H - w * L ** 2 / (8 * T)
    assert -sol.uplift_under_force(30.0, -P) == pytest.approx(deflection, rel=5e-3)
    assert H > 1.2 * T  # the anchored case is really different from a balance weight
    balance = find_static_equilibrium(read_catenary(single_wire(right="balance_weight", element="0.25 m"),
                                                    "wire.yaml"))
    assert -balance.uplift_under_force(30.0, -P) == pytest.approx(P * L / (4 * T), rel=5e-3)


def tensioned_beam_midspan_flexibility(L, T, EI):
    """Simply supported beam under tension, point load at midspan: deflection per newton."""
    l = (EI / T) ** 0.5
    return (L / 2 - l * np.tanh(L / (2 * l))) / (2 * T)


def test_trolley_midspan_elasticity_is_L_over_4T():
    model = load_catenary(MODELS / "catenaries" / "tram-trolley-30m.yaml")
    sol = find_static_equilibrium(model)
    L, T = model.span_lengths[3], model.contact_wire.tension
    x = model.support_x[3] + L / 2
    assert sol.uplift_under_force(x, 100.0) / 100.0 == pytest.approx(L / (4 * T), rel=0.02)


def test_element_length_convergence_against_tensioned_beam():
    """Elements share the slope at nodes, so the kink under a point load is smeared over an
    element: the error must fall at least by 40 % per halving of the element length."""
    exact = tensioned_beam_midspan_flexibility(30.0, 1e4, 150.0)
    errors = []
    for h in ("2 m", "1 m", "0.5 m", "0.25 m"):
        wire = single_wire(right="balance_weight", span="30 m", tension="10 kN", ei="150 N*m**2", element=h)
        sol = find_static_equilibrium(read_catenary(wire, "wire.yaml"))
        errors.append(abs(sol.uplift_under_force(15.0, 100.0) / 100.0 / exact - 1))
    assert all(e1 < 0.6 * e0 for e0, e1 in zip(errors, errors[1:])), errors
    assert errors[-1] < 1e-3


@pytest.fixture(scope="module")
def en50318():
    return find_static_equilibrium(load_catenary(MODELS / "catenaries" / "en50318-2002.yaml"))


@pytest.fixture(scope="module")
def benchmark55():
    return find_static_equilibrium(load_catenary(MODELS / "catenaries" / "benchmark-55m.yaml"))


@pytest.mark.parametrize("name", ["en50318", "benchmark55"])
def test_contact_wire_at_design_height(name, request):
    sol = request.getfixturevalue(name)
    assert sol.max_height_error() < 1e-3
    # supports are not corrected by form-finding: they must follow from the exact hold forces
    dy = sol.wire_dy("contact_wire")[sol.geometry.support_nodes]
    assert np.max(np.abs(dy)) < 1e-3


def test_messenger_sag_matches_string_statics_under_dropper_forces(en50318):
    """Sag at the droppers vs a string under the measured dropper forces. Next to a support the
    wire's bending stiffness rounds the kink and lifts the span by R l / 2T (l = sqrt(EI/T), R the
    support reaction; zero at the line ends), 4 mm here: that closed-form term is included."""
    sol = en50318
    model, geo = sol.model, sol.geometry
    d, mw = model.droppers, model.messenger_wire
    loads = sol.dropper_forces() + (d.clamp_mass_messenger_wire + sol.form.dropper_mass / 2) * G
    sag_exudyn = -sol.wire_dy("messenger_wire")
    for j in (0, 4, 9):
        sel = geo.dropper_span == j
        x0, L = geo.support_x[j], model.span_lengths[j]
        lx = geo.dropper_x[sel] - x0
        by_hand = string_sag_under_point_loads(lx, L, mw.mass_per_length * G, mw.tension, lx, loads[sel])
        l = (mw.bending_stiffness / mw.tension) ** 0.5
        R = [0.0 if k in (0, len(geo.support_x) - 1) else sol.form.messenger_support_preloads[k] for k in (j, j + 1)]
        by_hand -= (R[0] * (1 - lx / L) + R[1] * lx / L) * l / (2 * mw.tension)
        # measured from the chord between the (elastic) supports
        s0, s1 = sag_exudyn[geo.support_nodes[j]], sag_exudyn[geo.support_nodes[j + 1]]
        chord = s0 + (s1 - s0) * lx / L
        np.testing.assert_allclose(sag_exudyn[geo.dropper_nodes[sel]] - chord, by_hand, rtol=0.01)


def test_dropper_lengths_of_the_55m_set_have_the_published_shape(benchmark55):
    """Published nominal lengths (secondary): 1.017 ... 0.741 m. Their shape along the span is
    compared; the absolute level depends on how a source measures a dropper (clamps, wire axes)."""
    published = np.array([1.017, 0.896, 0.810, 0.758, 0.741, 0.758, 0.810, 0.896, 1.017])
    ours = benchmark55.form.dropper_lengths[benchmark55.geometry.dropper_span == 4]
    shape = (ours - ours[4]) - (published - published[4])
    assert np.max(np.abs(shape)) < 2e-3
    assert abs(np.mean(ours - published)) < 0.02  # level: documented offset of ~13 mm


def test_first_static_solve_falls_back_to_load_steps(monkeypatch):
    """The first static solve tries one load step; when that fails it starts again from the laid
    shape with three, and reaches the same equilibrium."""
    import pantocat.catenary.statics as statics

    model = load_catenary(MODELS / "catenaries" / "benchmark-55m.yaml")
    reference = find_static_equilibrium(model, 1.0)
    real, calls = statics.solve_static, []

    def first_one_step_fails(mbs, ss, what):
        calls.append(ss.staticSolver.numberOfLoadSteps)
        if len(calls) == 1:
            ss.staticSolver.newton.maxIterations = 1  # a genuinely failed Newton, state left mid-way
            try:
                real(mbs, ss, what)
            finally:
                ss.staticSolver.newton.maxIterations = 40
        return real(mbs, ss, what)

    monkeypatch.setattr(statics, "solve_static", first_one_step_fails)
    sol = statics.find_static_equilibrium(model, 1.0)
    assert calls[:2] == [1, 3]
    assert sol.max_height_error() < 1e-4
    np.testing.assert_allclose(sol.wire_dy("contact_wire"), reference.wire_dy("contact_wire"), atol=2e-5)
