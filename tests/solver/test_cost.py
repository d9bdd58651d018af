"""The cost estimate made before a run: its coordinates against the built models', and the
refusal of runs that would not fit."""
from dataclasses import replace
import re

import pytest

from pantocat.catenary.cable3d import cable_element
from pantocat.catenary.static_cache import cached_static_equilibrium
from pantocat.config.simulation import load_simulation, with_mode
from pantocat.config.solvers import SOLVERS, SolverCost, SolverSpec
from pantocat.errors import ConfigError
from pantocat.solver.cost import check_cost, estimate_cost
from pantocat.solver.registry import check, register_solver
from tests.conftest import STUDIES


@pytest.mark.parametrize("mode, built", [("fast", 5046), ("monolithic", 10090)])
def test_the_estimate_counts_the_coordinates_the_solvers_build(mode, built):
    """Built: the fast solver's coordinates (its solver info) and Exudyn's ODE2 size on the EN line
    at 0.5 m (docs/performance.md)."""
    cfg = load_simulation(STUDIES / "en50318-300kmh.yaml")
    est = estimate_cost(replace(cfg, solver=with_mode(cfg.solver, mode)))
    assert est.coordinates == pytest.approx(built, rel=0.03)
    assert est.steps == 4320 and 100 < est.memory_MiB < 1024


def test_cost_grows_linearly_with_the_line_and_the_refusal_names_the_key():
    cfg = load_simulation(STUDIES / "en50318-300kmh-fast.yaml")
    cat = cfg.catenary
    long = replace(cat, span_lengths=cat.span_lengths * 5, dropper_positions=cat.dropper_positions * 5,
                   presag_at_droppers=cat.presag_at_droppers * 5)
    a, b = estimate_cost(cfg), estimate_cost(replace(cfg, catenary=long))
    assert b.coordinates / a.coordinates == pytest.approx(5.0, rel=0.02)
    check_cost(replace(cfg, catenary=long))  # 50 spans on the fast solver: fits
    absurd = replace(cfg, solver=replace(cfg.solver, element_length=1e-4))
    with pytest.raises(ConfigError, match=r"solver\.element_length.*coordinates.*--force"):
        check_cost(absurd)


def test_a_3d_run_counts_six_coordinates_per_cable_node():
    """The 3D ANCF cable node has six coordinates (x, y, z and their slopes): the estimate of a 3D
    run against the ODE2 size of the 3D line it builds, and against the planar estimate."""
    cfg = load_simulation(STUDIES / "en50318-300kmh-3d.yaml")
    cat, n = cfg.catenary, 3
    lateral = replace(cat.lateral, contact_wire=cat.lateral.contact_wire[:n + 1],
                      messenger_wire=cat.lateral.messenger_wire[:n + 1])
    cat = replace(cat, span_lengths=cat.span_lengths[:n], dropper_positions=cat.dropper_positions[:n],
                  presag_at_droppers=cat.presag_at_droppers[:n], lateral=lateral)
    cfg = replace(cfg, catenary=cat)
    est3, est2 = estimate_cost(cfg), estimate_cost(replace(cfg, dimensions=2))
    pantograph_part = 6 * len(cfg.pantographs)
    assert (est3.coordinates - pantograph_part) / (est2.coordinates - pantograph_part) == pytest.approx(6 / 4)
    built = cached_static_equilibrium(cat, cfg.solver.element_length, n_probes=1, dimensions=3)
    assert est3.coordinates - pantograph_part == pytest.approx(built.mbs.systemData.ODE2Size(), rel=0.03)
    assert est3.run_time_s > est2.run_time_s


def test_every_solver_costs_its_dimensions_and_the_cable_elements_agree():
    """The cost table's coordinates per node of an ANCF solver are the cable elements' own."""
    for spec in SOLVERS.values():
        assert set(spec.dimensions) <= set(spec.cost.coordinates_per_node), spec.name
    for name in ("monolithic", "cosim"):
        per_node = SOLVERS[name].cost.coordinates_per_node
        assert all(per_node[d] == cable_element(d).per_node for d in per_node), name


@pytest.fixture
def planar_only():
    """A toy solver with a planar model only, registered as a plug-in would be
    (tests/architecture/test_extension_points.py); the table as it was afterwards. Every shipped
    solver runs 3D, so without it the refusal would have nothing to refuse."""
    saved = dict(SOLVERS)
    spec = SolverSpec("planar_only", "", "a toy with a planar model only",
                      SolverCost({2: 2}, 150.0, 5e3, 1e-7), dimensions=(2,), friction=False, solution_file=False)
    register_solver(spec, planar=object())
    yield spec
    SOLVERS.clear()
    SOLVERS.update(saved)


def test_a_solver_without_a_3d_model_is_refused_by_name(planar_only):
    """The refusal, by the cost estimate and by the configuration check before a run, names the
    solver and every solver of the table that does run 3D, none other; the same run in 2D is taken."""
    cfg = replace(load_simulation(STUDIES / "en50318-300kmh-fast.yaml"), dimensions=2)
    cfg = replace(cfg, solver=with_mode(cfg.solver, planar_only.name))
    assert estimate_cost(cfg).coordinates > 0
    check(cfg)  # the planar run is accepted
    for refuse in (estimate_cost, check):
        with pytest.raises(ConfigError) as err:
            refuse(replace(cfg, dimensions=3))
        message = str(err.value)
        assert f"mode '{planar_only.name}' has no 3D model" in message and "solver.mode" in message
        named = set(re.findall(r"the (\w+) solver", message))
        assert named == {s.name for s in SOLVERS.values() if 3 in s.dimensions} and planar_only.name not in named
