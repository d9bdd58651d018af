"""Exudyn's timer breakdown carried out of a monolithic run for the benchmark: off by default, and when
on the same results bit for bit, the timers filled and nothing printed on stdout."""
from dataclasses import replace

import numpy as np

from pantocat.config.catenary import load_catenary
from pantocat.config.pantograph import LumpedMass, LumpedPantograph, StripModel
from pantocat.config.simulation import OutputSettings, PantographPlacement, SimulationConfig
from pantocat.solver import monolithic
from pantocat.solver.registry import simulate
from pantocat.post.tables import TIMER_KEYS
from pantocat.studies.benchmark import _timer_shares
from tests.conftest import MODELS


def _short_run() -> SimulationConfig:
    cat = load_catenary(MODELS / "catenaries" / "tram-trolley-30m.yaml")
    head = LumpedPantograph("constant force", "test", (LumpedMass("head", 5.0, 20.0, 60.0),), 100.0, 0.0, 0.0,
                            (StripModel("head", 0.0),))
    cfg = SimulationConfig("timers", "test", cat, (PantographPlacement("p", head, cat.support_x[3] + 10.0),),
                           speed=20.0, distance=2.0)
    return replace(cfg, output=OutputSettings(solution_file=False))


def test_the_timers_are_off_by_default_and_on_change_no_result(capfd):
    cfg = _short_run()
    plain = simulate(cfg)
    assert "exudyn_timers" not in plain.info
    capfd.readouterr()
    monolithic.collect_exudyn_timers(True)
    try:
        timed = simulate(cfg)
    finally:
        monolithic.collect_exudyn_timers(False)
    assert capfd.readouterr().out == ""  # Exudyn's timer print stays off (verboseMode 0)
    np.testing.assert_array_equal(timed.strips[0].force, plain.strips[0].force)
    np.testing.assert_array_equal(timed.strips[0].height, plain.strips[0].height)
    t = timed.info["exudyn_timers"]
    assert t["ODE2RHS"] > 0 and t["newtonIncrement"] > 0 and t["factorization"] > 0
    assert sum(t[name] for name in TIMER_KEYS) <= t["total"] * (1 + 1e-9)
    shares = _timer_shares(t)["exudyn_timer_shares"]
    assert 0 < shares["ode2_rhs"] < 1 and set(shares) == set(TIMER_KEYS.values())
