"""`pantocat bench`'s cases carry Exudyn's timer shares (monolithic solver), run in their own process."""
from pantocat.post.tables import TIMER_KEYS, timer_table
from pantocat.studies.benchmark import run_case
from tests.solver.test_exudyn_timers import _short_run


def test_a_monolithic_bench_case_reports_exudyn_timer_shares_and_prints_them():
    c = run_case(_short_run())
    assert "error" not in c, c
    shares = c["exudyn_timer_shares"]
    assert set(shares) == set(TIMER_KEYS.values()) and 0 < shares["ode2_rhs"] < 1
    assert 0 < sum(shares.values()) <= 1 + 1e-9
    lines = timer_table({"cases": {"monolithic/short": c}})
    assert lines[0].startswith("Exudyn timers") and lines[1].startswith("monolithic/short")
