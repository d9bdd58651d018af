"""`pantocat bench` machinery (quick mode): every case runs in its own process and reports."""
import math

import pytest

from pantocat.studies.benchmark import benchmark


@pytest.mark.slow
def test_quick_benchmark_reports_every_case():
    r = benchmark(quick=True)
    names = {"en50318_300kmh", "spans_5", "spans_10", "spans_20", "two_pantographs"}
    assert set(r["cases"]) == ({f"{s}/{n}" for s in ("monolithic", "fast") for n in names}
                               | {"monolithic/en50318_300kmh_3d"})
    assert r["cost_3d_over_planar"]["wall_s"] > 0
    for name, c in r["cases"].items():
        assert "error" not in c, (name, c)
        assert c["rtf"] == pytest.approx(c["wall_s"] / c["simulated_s"])
        assert c["steps"] > 0 and c["newton_per_step"] >= 1 and c["peak_memory_MiB"] > 10
    assert r["cases"]["fast/two_pantographs"]["pantographs"] == 2
    assert all(math.isfinite(e) for e in r["cost_exponent_5_to_20_spans"].values())
    # the fast solver runs the same physics: the same mean force within 1 %
    for n in names:
        assert r["cases"][f"fast/{n}"]["mean_force_N"] == pytest.approx(r["cases"][f"monolithic/{n}"]["mean_force_N"], rel=0.01)
