"""docs/scripts/defect_signatures.py runs end to end, and the defects reach the fast solver: the
filtered contact force past the broken dropper differs from the healthy line's."""
import re

from tests.docs.test_scripts import run_script


def test_defect_signature_script_shows_the_broken_dropper_in_the_force(tmp_path):
    out = run_script("defect_signatures.py", str(tmp_path / "fig.png"), cwd=tmp_path)
    assert (tmp_path / "fig.png").stat().st_size > 10_000
    assert re.search(r"std_N\s+healthy\s+[\d.]+\s+defects\s+[\d.]+", out), out
    delta = float(re.search(r"max \|ΔF\| \(N\): ([\d.]+)", out).group(1))
    assert delta > 5.0, out  # a broken dropper is a soft spot the pantograph feels
