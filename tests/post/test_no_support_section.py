"""A section that holds no support: the summary says so (null, not NaN, which is not JSON) and
the run table prints it in words."""
import json

from tests.conftest import MODELS, tiny_simulation
from pantocat.config.simulation import load_simulation, with_mode
from pantocat.post.summary import summarize
from pantocat.post.tables import run_table
from pantocat.solver.registry import simulate


def test_a_section_without_supports_has_no_uplift_figure(tmp_path):
    # poles every 30 m, the section 41-47 m
    cfg = load_simulation(tiny_simulation(tmp_path, MODELS / "pantographs" / "en50318-2mass.yaml"))
    cfg = cfg.with_changes(solver=with_mode(cfg.solver, "fast"))
    s = summarize(simulate(cfg))
    assert s["uplift_max_mm"] is None
    json.loads(json.dumps(s, allow_nan=False))
    assert "none (the section holds no support)" in run_table(s)
    assert "nan" not in run_table(s)
