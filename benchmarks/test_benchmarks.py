"""pytest-benchmark suite (not part of the test run): ``pytest benchmarks --benchmark-only``.

Each benchmark records the real-time factor (wall / simulated time) and a same-run baseline
(the catenary alone, no pantograph) in ``extra_info``, so results compare across machines as ratios.
The full figures come from ``pantocat bench`` (docs/performance.md).
"""
from dataclasses import replace

import pytest

from pantocat.catenary.statics import find_static_equilibrium
from pantocat.config.registry import resolve
from pantocat.config.simulation import load_simulation, with_mode
from pantocat.solver.registry import simulate

CFG = load_simulation(resolve("en50318-300kmh", "study"))
CFG = replace(CFG, output=replace(CFG.output, solution_file=False))


def test_form_finding(benchmark):
    sol = benchmark.pedantic(find_static_equilibrium, args=(CFG.catenary,), rounds=3)
    benchmark.extra_info["max_height_error_mm"] = sol.max_height_error() * 1e3


@pytest.mark.parametrize("solver", ["monolithic", "fast"])
@pytest.mark.parametrize("distance", [40.0])
def test_dynamics_real_time_factor(benchmark, distance, solver):
    cfg = replace(CFG, distance=distance, solver=with_mode(CFG.solver, solver))
    result = benchmark.pedantic(simulate, args=(cfg,), rounds=1)
    sim = float(result.time[-1] - result.time[0])
    benchmark.extra_info["simulated_s"] = sim
    benchmark.extra_info["rtf_dynamics"] = result.wall_time["dynamics"] / sim
    benchmark.extra_info["newton_per_step"] = result.newton_iterations / result.steps
