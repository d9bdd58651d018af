"""Defects of a real line against closed forms of the static line (docs/defects.md).

Each defective line is the EN 50318 line with one defect, form-found as designed and then solved
with the defect (``catenary/statics.with_defects``); ``healthy_cw_dy`` is the same line's CW height
without it, on the same mesh."""
from dataclasses import replace

import numpy as np
import pytest
from scipy.sparse.linalg import spsolve

from pantocat.catenary.defects import dropper_index
from pantocat.catenary.linear_line import linear_line
from pantocat.catenary.statics import find_static_equilibrium
from pantocat.config.catenary import Defect, load_catenary
from tests.conftest import MODELS

EN = MODELS / "catenaries" / "en50318-2002.yaml"
SPAN, DROPPER = 6, 5          # the central dropper of span 6: x = 330 m, neighbours 6.5 m away
HARD_SPOT_X = 313.75          # mid-way between droppers 3 and 4 of span 6: an elasticity sample point


@pytest.fixture(scope="module")
def line():
    return load_catenary(EN)


@pytest.fixture(scope="module")
def design(line):
    return find_static_equilibrium(line)


def solve_with(line, *defects, dimensions=2):
    return find_static_equilibrium(replace(line, defects=tuple(defects)), dimensions=dimensions)


def height_at(sol, x, dy=None):
    dy = sol.wire_dy("contact_wire") if dy is None else dy
    return float(np.interp(x, sol.geometry.node_x, dy))


def test_point_mass_sinks_the_wire_by_its_weight_times_the_elasticity(line, design):
    # the elasticity as `pantocat static` computes it (uplift under a 100 N probe / 100 N)
    elasticity = design.uplift_under_force(HARD_SPOT_X, 100.0) / 100.0
    mass = 5.0
    sol = solve_with(line, Defect("point_mass", position=HARD_SPOT_X, mass=mass))
    change = height_at(sol, HARD_SPOT_X) - height_at(sol, HARD_SPOT_X, sol.healthy_cw_dy)
    expected = -mass * line.gravity * elasticity
    assert expected < -0.01  # a visible hard spot: ~19 mm on this line
    assert change == pytest.approx(expected, rel=0.05)


def test_shortened_dropper_raises_the_wire_by_the_linear_share(line, design):
    """Linear prediction: shortening a dropper of stiffness k by Δ acts on the line (with that
    dropper) as the pair of forces kΔ pulling its CW clamp up and its MW clamp down, so the CW rises
    by k (E_cc - E_cm) Δ; E_cc - E_cm is the CW clamp's response to that unit pair, solved with the
    line's static stiffness K (``linear_line``) about the design's static state."""
    i = dropper_index(line, SPAN, DROPPER)
    lin = linear_line(design)
    y = design.handles.contact_wire.cable.Y
    node = design.geometry.dropper_nodes[i]
    cw, mw = lin.dofs("contact_wire", node, y), lin.dofs("messenger_wire", node, y)
    pair = np.zeros(lin.size)
    pair[cw], pair[mw] = 1.0, -1.0
    share = design.form.dropper_stiffness[i] * spsolve(lin.stiffness.tocsc(), pair)[cw]
    assert 0.2 < share < 0.8  # neither a rigid dropper (1) nor none (0)
    delta = 0.02
    sol = solve_with(line, Defect("dropper_length", span=SPAN, dropper=DROPPER, error=-delta))
    x = design.geometry.dropper_x[i]
    rise = height_at(sol, x) - height_at(sol, x, sol.healthy_cw_dy)
    assert rise == pytest.approx(share * delta, rel=0.05)


def test_missing_dropper_leaves_the_sag_of_the_doubled_interval(line, design):
    """The CW between the neighbours of a broken dropper hangs as a string over their doubled
    interval: w l1 l2 / (2T) below their chord, plus the clamp left on it, P l1 l2 / (T L)."""
    i = dropper_index(line, SPAN, DROPPER)
    sol = solve_with(line, Defect("dropper_missing", span=SPAN, dropper=DROPPER))
    xs = design.geometry.dropper_x[i - 1:i + 2]
    y_left, y_mid, y_right = (height_at(sol, x) for x in xs)
    l1, l2 = xs[1] - xs[0], xs[2] - xs[1]
    cw, d, g = line.contact_wire, line.droppers, line.gravity
    clamp = (d.clamp_mass_contact_wire + design.form.dropper_mass[i] / 2) * g
    expected = cw.mass_per_length * g * l1 * l2 / (2 * cw.tension) + clamp * l1 * l2 / (cw.tension * (l1 + l2))
    chord = y_left + (y_right - y_left) * l1 / (l1 + l2)
    assert sol.dropper_forces()[i] == 0.0
    assert np.all(np.isfinite(linear_line(sol).droppers.u0))  # the linearised line takes it too
    assert chord - y_mid == pytest.approx(expected, rel=0.05)


def test_a_line_without_defects_is_the_design(line, design):
    assert line.defects == ()
    assert design.healthy_cw_dy is None
    assert design.max_height_error() < 1e-4


def test_wear_lifts_the_lighter_wire_and_keeps_its_tension(line, design):
    sol = solve_with(line, Defect("wear", position=305.0, end=315.0, remaining_section=0.7))
    assert height_at(sol, 310.0) - height_at(sol, 310.0, sol.healthy_cw_dy) > 0.002  # less weight to carry
    assert sol.contact_wire_tension(310.0) == pytest.approx(design.contact_wire_tension(310.0), rel=0.01)
    e = sol.handles.contact_wire.element_at(310.0)[0]
    p = sol.mbs.GetObject(e)
    assert p["massPerLength"] == pytest.approx(0.7 * line.contact_wire.mass_per_length)
    assert p["bendingStiffness"] == pytest.approx(0.49 * line.contact_wire.bending_stiffness)


def test_steady_arm_set_high_lifts_its_support_by_the_spring_share(line, design):
    """An arm raised by e pushes the CW with k e more; the wire at the support rises by
    k e times the line's elasticity at the support (the arm's own spring included)."""
    k, error, support = 600.0, 0.02, 6
    x = line.support_x[support - 1]
    sol = solve_with(line, Defect("steady_arm", support=support, error=error, stiffness=k))
    rise = height_at(sol, x) - height_at(sol, x, sol.healthy_cw_dy)
    # with the arm stiffened to k, the support's elasticity is that of the changed line
    stiffer = solve_with(line, Defect("steady_arm", support=support, error=0.0, stiffness=k))
    elasticity = stiffer.uplift_under_force(x, 10.0) / 10.0
    assert rise == pytest.approx(k * error * elasticity, rel=0.05)


def test_defects_in_3d_stagger_error_and_point_mass(line):
    sol = solve_with(line, Defect("stagger_error", support=6, error=0.1),
                     Defect("point_mass", position=HARD_SPOT_X, mass=5.0), dimensions=3)
    z = sol.wire_z("contact_wire")[sol.geometry.support_nodes]
    design_z = np.asarray(line.lateral.contact_wire)
    assert z[5] - design_z[5] == pytest.approx(0.1, abs=0.002)  # the arm holds the wire where it is set
    assert np.max(np.abs(np.delete(z - design_z, 5))) < 0.002
    sag = height_at(sol, HARD_SPOT_X, sol.healthy_cw_dy) - height_at(sol, HARD_SPOT_X)
    assert 0.015 < sag < 0.023  # the planar line's 18.8 mm, give or take the stagger


def test_the_fast_solver_catenary_carries_the_defects(line, design):
    """The fast solver's line (``catenary/linear_line.py``): the point mass on the CW's lumped
    masses, the broken dropper without stiffness, the worn elements lighter."""
    from pantocat.catenary.linear_line import linear_line

    defects = (Defect("point_mass", position=HARD_SPOT_X, mass=5.0), Defect("dropper_missing", span=6, dropper=5),
               Defect("wear", position=320.0, end=326.0, remaining_section=0.5))
    sick = replace(line, defects=defects)
    sol = find_static_equilibrium(sick, n_probes=1)
    fc, fh = linear_line(sol), linear_line(find_static_equilibrium(line, n_probes=1))
    node = int(np.argmin(np.abs(sol.geometry.node_x - HARD_SPOT_X)))
    healthy_node = int(np.argmin(np.abs(design.geometry.node_x - HARD_SPOT_X)))
    y = lambda f, nodes: f.dofs("contact_wire", nodes, f.cable.Y)  # noqa: E731
    extra = fc.mass.diagonal()[y(fc, node)] - fh.mass.diagonal()[y(fh, healthy_node)]
    assert extra == pytest.approx(5.0, rel=0.02)  # the consistent wire mass differs with the mesh
    assert fc.droppers.stiffness[dropper_index(line, 6, 5)] == 0.0
    assert np.count_nonzero(fc.droppers.stiffness == 0.0) == 1
    # the height coordinates' entries of the (consistent + lumped) mass add up to the wire's mass
    cw_mass = lambda f: f.mass.tocsr()[y(f, np.arange(len(f.contact_wire.nodes)))][:, y(f, np.arange(len(f.contact_wire.nodes)))].sum()  # noqa: E731
    worn = 0.5 * line.contact_wire.mass_per_length * 6.0
    assert cw_mass(fc) - cw_mass(fh) == pytest.approx(5.0 - worn, abs=0.02)


def test_a_dropper_slack_in_the_static_state_leaves_the_fast_line_at_rest(line):
    """A dropper 30 mm too long hangs slack; the fast solver's line must start in its static
    balance all the same: the support next to it stays still before the pantograph gets there."""
    from pantocat.config.simulation import load_simulation
    from pantocat.solver.registry import simulate
    from tests.conftest import STUDIES

    sick = replace(line, defects=(Defect("dropper_length", span=6, dropper=1, error=0.03),))
    cfg = load_simulation(STUDIES / "en50318-300kmh-fast.yaml")
    cfg = replace(cfg, catenary=sick, distance=20.0, output=replace(cfg.output, solution_file=False),
                  analysis=replace(cfg.analysis, section=(15.0, 30.0)))
    static = find_static_equilibrium(sick, n_probes=1)
    assert static.dropper_forces()[dropper_index(line, 6, 1)] == 0.0  # slack at rest
    # the linear line keeps its slack (the wires must close it before it pulls again), the others taut
    from pantocat.catenary.linear_line import linear_line

    lin, i = linear_line(static), dropper_index(line, 6, 1)
    u = lin.droppers.stretch(lin.q_static)
    d = lin.droppers
    y = lin.reference + lin.q_static
    gap = y[d.top[i, 0]] - y[d.bottom[i, 0]] - static.form.dropper_lengths[i]  # its length less its free length
    assert gap < -1e-3 and u[i] == pytest.approx(gap, rel=1e-3)
    assert np.all(np.delete(u, i) > 0.0)
    r = simulate(cfg, static=static)
    k = list(np.asarray(r.support_x)).index(300.0)
    uplift = np.asarray(r.support_uplift)[:, k] if np.ndim(r.support_uplift) == 2 else np.asarray(r.support_uplift[k])
    assert np.max(np.abs(uplift)) < 1e-4  # 0.2 s after the start, 290 m ahead of the pantograph
