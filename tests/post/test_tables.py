"""The text tables the commands print (post/tables.py), on small summaries."""
from pantocat.post.tables import target_lines


def test_a_figure_is_met_below_its_target_and_the_sweep_ratio_above_it():
    lines = target_lines({"fast_dynamics_ms_per_step": {"value": 0.12, "target": 0.10},
                          "fast_cost_exponent": {"value": 1.05, "target": 1.1},
                          "sweep_vs_one_process_per_case": {"value": 3.5, "target": 3.0}})
    assert lines == ["target fast_dynamics_ms_per_step: 0.120 (target <= 0.1): missed",
                     "target fast_cost_exponent: 1.050 (target <= 1.1): met",
                     "target sweep_vs_one_process_per_case: 3.500 (target >= 3.0): met"]


def test_the_3d_step_is_printed_beside_the_planar_one():
    lines = target_lines({"fast_3d_dynamics_ms_per_step": {"ms_3d": 0.2, "planar": 0.08, "ratio": 2.5}})
    assert lines == ["fast 3D / planar dynamics per step: 0.200 / 0.080 ms = 2.50x (same run)"]
