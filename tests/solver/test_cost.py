"""The cost estimate made before a run: its coordinates against the built models', and the
refusal of runs that would not fit."""
from dataclasses import replace

import pytest

from pantocat.config.simulation import load_simulation, with_mode
from pantocat.errors import ConfigError
from pantocat.solver.cost import check_cost, estimate_cost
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
