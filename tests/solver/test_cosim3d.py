"""The co-simulation in 3D (3D ANCF catenary on the FE side, 3D pantograph on the MB side) against
the monolithic 3D run: the same forces, the same contact position on the strip and the horns."""
from dataclasses import replace

import numpy as np
import pytest

from pantocat.config.simulation import load_simulation
from pantocat.config.three_d import LateralInput
from pantocat.pantograph.head3d import ON_HORN
from pantocat.post.compare import statistics_table
from pantocat.solver.registry import simulate
from pantocat.solver.result import RunResult
from tests.conftest import STUDIES

# the acceptance of the 3D co-simulation against the monolithic 3D run (relative; lateral in m)
TOLERANCE = {"mean_N": 0.005, "std_N": 0.02, "max_N": 0.05, "min_N": 0.05}
LATERAL_M = 2e-3


def short(study: str, start: float, distance: float, lateral: LateralInput | None = None):
    cfg = load_simulation(STUDIES / study)
    pl = replace(cfg.pantographs[0], start=start, **({"lateral": lateral} if lateral is not None else {}))
    return replace(cfg, pantographs=(pl,), distance=distance, output=replace(cfg.output, solution_file=False),
                   analysis=replace(cfg.analysis, section=(start, start + distance)))


def both(cfg) -> tuple[RunResult, RunResult]:
    """(monolithic, cosim) runs of cfg."""
    return (simulate(replace(cfg, solver=replace(cfg.solver, mode="monolithic"))),
            simulate(replace(cfg, solver=replace(cfg.solver, mode="cosim"))))


def check_agreement(mono: RunResult, cosim: RunResult) -> None:
    print()
    for row in statistics_table(cosim, mono):
        print(f"{row['quantity']:8s} monolithic {row['reference']:9.3f} cosim {row['value']:9.3f} "
              f"{100 * row['rel_diff']:+.3f} %")
        if row["quantity"] in TOLERANCE:
            assert abs(row["rel_diff"]) < TOLERANCE[row["quantity"]], row
    for a, b in zip(mono.strips, cosim.strips):
        assert cosim.time == pytest.approx(mono.time)
        print(f"lateral position: largest difference {np.max(np.abs(a.lateral - b.lateral)):.2e} m; "
              f"force mismatch RMS {cosim.info['force_mismatch_rms_N']:.3f} N")
        assert np.max(np.abs(a.lateral - b.lateral)) < LATERAL_M
        assert np.array_equal(a.zone, b.zone)


@pytest.mark.extended
def test_lumped_3d_cosim_follows_the_monolithic_3d_run_past_a_support():
    mono, cosim = both(short("en50318-300kmh-3d.yaml", 50.0, 20.0))  # passes the support at 60 m
    check_agreement(mono, cosim)
    assert cosim.info["dimensions"] == 3 and cosim.info["force_mismatch_rms_N"] < 0.5
    # it follows the zig-zag: at the support (stagger -0.2 m) the wire runs 0.2 m left on the strip
    assert np.min(cosim.strips[0].lateral) == pytest.approx(-0.2, abs=5e-3)


@pytest.mark.slow
def test_wire_on_the_horn_pushes_sideways_as_in_the_monolithic_run():
    # the centre line 0.6 m to the left puts the wire on the right horn (tests/solver/test_dynamics3d.py)
    mono, cosim = both(short("en50318-300kmh-3d.yaml", 10.0, 4.0, LateralInput(offset=-0.6)))
    s, m = cosim.strips[0], mono.strips[0]
    assert np.all(s.zone == ON_HORN)
    assert np.min(s.lateral_force[1:]) > 1.0  # N, outwards on the wire
    assert np.max(np.abs(s.lateral_force - m.lateral_force)) < 0.02 * np.max(np.abs(m.lateral_force))
    check_agreement(mono, cosim)


@pytest.mark.extended
def test_rigid_multibody_3d_cosim_follows_the_monolithic_3d_run():
    mono, cosim = both(short("en50318-300kmh-multibody-3d.yaml", 50.0, 15.0))
    assert cosim.info["mb_method"] == "generalized-alpha"  # the linkage's joints: implicit MB side
    check_agreement(mono, cosim)
    # the run starts where the monolithic one does: the MB side's initial accelerations see the wire
    assert abs(cosim.strips[0].force[1] - mono.strips[0].force[1]) < 0.5  # N


def test_a_3d_cosim_with_a_section_beyond_the_line_exits_2_naming_file_and_key(tmp_path):
    import yaml

    from tests.cli.test_cli_errors import run_cli
    from tests.conftest import MODELS

    d = yaml.safe_load((STUDIES / "en50318-300kmh-3d.yaml").read_text())
    d["catenary"] = str(MODELS / "catenaries" / "en50318-2002.yaml")
    d["pantographs"][0]["model"] = str(MODELS / "pantographs" / "en50318-2mass.yaml")
    d["solver"]["mode"] = "cosim"
    d["analysis"]["section"] = ["100 m", "5000 m"]
    f = tmp_path / "sim.yaml"
    f.write_text(yaml.safe_dump(d))
    r = run_cli("run", str(f), "--out", str(tmp_path / "run"), cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    assert "sim.yaml: analysis.section: ends at 5000 m, beyond the line" in r.stderr
    assert "Traceback" not in r.stderr and not (tmp_path / "run").exists()
