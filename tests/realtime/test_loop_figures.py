"""The loop's accuracy figures on the whole EN 50318 run at 300 km/h (studies/realtime-en50318-300kmh.yaml),
the rig answering in lockstep (the numerics of the loop, apart from this machine's timing; the
real-time loop's own figures are benchmarks/realtime_loop.py's): zero delay reproduces the offline
run of the same file within 1 % on the mean and 3 % on sigma, force- or displacement-driven, planar
and 3D (studies/en50318-300kmh-3d-fast.yaml), and a multibody pantograph on the Exudyn rig
against the fast co-simulation; with a
2 ms actuator delay and its compensation within 2 % and 5 %, and the compensation at least halves
the RMS difference of the filtered forces that the uncompensated delay leaves."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from pantocat.config.simulation import load_simulation
from pantocat.post.statistics import in_section, lowpass
from pantocat.post.summary import summarize
from pantocat.realtime.commands import run_result
from pantocat.realtime.model import loop_config
from pantocat.solver.registry import simulate

from tests.conftest import STUDIES
from .conftest import lockstep

pytestmark = pytest.mark.extended


@pytest.fixture(scope="module")
def study():
    return load_simulation(STUDIES / "realtime-en50318-300kmh.yaml")


@pytest.fixture(scope="module")
def offline(study):
    return simulate(study)


def _loop(study, delay=0.0, **changes):
    cfg = replace(study, realtime=replace(loop_config(study).realtime, **changes))
    cat, loop, _ = lockstep(cfg, delay)
    assert loop.out.done == loop.out.steps and not loop.out.bridged.any()
    return run_result(cat, loop.out, np.zeros(1))


def _stats(result):
    return summarize(result)["pantographs"][0]["stats"]


def _rms(result, offline):
    cfg = offline.config
    sel = in_section(offline.positions["pantograph"], cfg.section())
    a, b = (lowpass(r.strips[0].force, cfg.solver.time_step) for r in (result, offline))
    return float(np.sqrt(np.mean((a[sel] - b[sel]) ** 2)))


@pytest.mark.parametrize("drive", ["force", "displacement"])
def test_zero_delay_reproduces_the_offline_run(study, offline, drive):
    got, want = _stats(_loop(study, drive=drive)), _stats(offline)
    assert got["mean_N"] == pytest.approx(want["mean_N"], rel=0.01)
    assert got["std_N"] == pytest.approx(want["std_N"], rel=0.03)


def test_a_2_ms_delay_compensated_stays_near_the_offline_run_and_the_compensation_counts(study, offline):
    compensated = _loop(study, 0.002, compensation=0.002)
    got, want = _stats(compensated), _stats(offline)
    assert got["mean_N"] == pytest.approx(want["mean_N"], rel=0.02)
    assert got["std_N"] == pytest.approx(want["std_N"], rel=0.05)
    uncompensated = _loop(study, 0.002)
    assert _rms(compensated, offline) < 0.5 * _rms(uncompensated, offline)


@pytest.fixture(scope="module")
def study3d():
    return load_simulation(STUDIES / "en50318-300kmh-3d-fast.yaml")


@pytest.fixture(scope="module")
def offline3d(study3d):
    return simulate(study3d)


@pytest.mark.parametrize("drive", ["force", "displacement"])
def test_zero_delay_reproduces_the_offline_run_in_3d(study3d, offline3d, drive):
    """The 3D fast line (stagger, heads across the track): the same vertical exchange."""
    got, want = _stats(_loop(study3d, drive=drive)), _stats(offline3d)
    assert got["mean_N"] == pytest.approx(want["mean_N"], rel=0.01)
    assert got["std_N"] == pytest.approx(want["std_N"], rel=0.03)


def test_a_multibody_pantograph_in_exudyn_on_the_rig_reproduces_the_fast_cosimulation():
    """rig-sim's Exudyn rig (the linkage in its own system, the co-simulation's pantograph side) at
    zero delay against the offline fast co-simulation of the same file."""
    from pantocat.realtime.rig_exudyn import ExudynRig

    study = load_simulation(STUDIES / "en50318-300kmh-multibody-fast.yaml")
    rig = ExudynRig(study.pantographs[0].model, study.contact, contact_wire_height=study.catenary.contact_wire_height)
    cfg = replace(study, realtime=loop_config(study).realtime)
    cat, loop, _ = lockstep(cfg, rig=rig)
    assert loop.out.done == loop.out.steps and not loop.out.bridged.any()
    got, want = _stats(run_result(cat, loop.out, np.zeros(1))), _stats(simulate(study))
    assert got["mean_N"] == pytest.approx(want["mean_N"], rel=0.01)
    assert got["std_N"] == pytest.approx(want["std_N"], rel=0.03)
