"""The multibody pantograph with flexible rods (Craig-Bampton tie rod and levelling rod) in 3D,
against its rigid twin (the same file with the rods rigid, of the tubes' mass and inertia:
pantograph/flexible_body.py::rigid_twin): on the EN 50318 line at 300 km/h over 30 m the contact
force keeps its mean and spread (the rods bend at 17-48 Hz in the pantograph), the FRF at the
strips follows the twin's at 2-20 Hz and changes by less than 2 % from 8 to 16 modes per rod.

Finite-element builds of both rods (about a minute each on a first run, then cached) and a 3D run:
the extended tier."""
import time
from dataclasses import replace

import numpy as np
import pytest

from pantocat.config.simulation import load_simulation, with_mode
from pantocat.pantograph.flexible_body import rigid_twin
from pantocat.solver.registry import simulate
from pantocat.studies.frf import frf
from tests.conftest import STUDIES

pytestmark = pytest.mark.extended

STUDY = STUDIES / "en50318-300kmh-multibody-flexible-3d.yaml"
START, DISTANCE = 10.0, 30.0   # m


def _short(cfg):
    return replace(cfg, pantographs=(replace(cfg.pantographs[0], start=START),), distance=DISTANCE,
                   output=replace(cfg.output, solution_file=False),
                   analysis=replace(cfg.analysis, section=(START, START + DISTANCE)))


@pytest.fixture(scope="module")
def runs():
    flexible = _short(load_simulation(STUDY))
    twin = replace(flexible, pantographs=(replace(flexible.pantographs[0],
                                                  model=rigid_twin(flexible.pantographs[0].model)),))
    out = {}
    for name, cfg in (("rigid twin", twin), ("flexible", flexible)):
        t0 = time.process_time()
        r = simulate(cfg)
        out[name] = (r, time.process_time() - t0)
    return out


def test_flexible_rods_keep_the_contact_force_of_their_rigid_twin(runs):
    (rigid, cpu_r), (flex, cpu_f) = runs["rigid twin"], runs["flexible"]
    fr, ff = rigid.total_force("multibody"), flex.total_force("multibody")
    print(f"rigid twin: mean {fr.mean():.2f} N, sigma {fr.std():.2f} N, cpu {cpu_r:.1f} s "
          f"(dynamics wall {rigid.wall_time['dynamics']:.1f} s); flexible: mean {ff.mean():.2f} N, "
          f"sigma {ff.std():.2f} N, cpu {cpu_f:.1f} s (dynamics wall {flex.wall_time['dynamics']:.1f} s)")
    assert np.all(np.isfinite(ff)) and ff.min() >= 0.0
    assert ff.mean() == pytest.approx(fr.mean(), rel=0.03)
    assert ff.std() == pytest.approx(fr.std(), rel=0.10)


@pytest.fixture(scope="module")
def planar_cosims():
    """The same 30 m on the planar line with the co-simulations, which build the flexible
    pantograph in a 3D system of its own (the fast catenary, and the ANCF one), and the rigid twin
    on the fast catenary."""
    cfg = _short(load_simulation(STUDIES / "en50318-300kmh-multibody-flexible-fast.yaml"))
    twin = replace(cfg, pantographs=(replace(cfg.pantographs[0], model=rigid_twin(cfg.pantographs[0].model)),))
    out = {mode: simulate(replace(cfg, solver=with_mode(cfg.solver, mode))) for mode in ("fast_cosim", "cosim")}
    out["fast_cosim twin"] = simulate(twin)
    return {k: r.total_force("multibody") for k, r in out.items()}


def test_the_flexible_pantograph_on_the_fast_catenary_follows_the_ancf_co_simulation(planar_cosims):
    """Same pantograph side, two catenaries: the performance issue's limits for the fast catenary."""
    ref, got = planar_cosims["cosim"], planar_cosims["fast_cosim"]
    print(f"fast_cosim: mean {got.mean():.2f} / sigma {got.std():.2f} / max {got.max():.1f} / min {got.min():.1f} N; "
          f"cosim (ANCF) {ref.mean():.2f} / {ref.std():.2f} / {ref.max():.1f} / {ref.min():.1f} N")
    assert got.mean() == pytest.approx(ref.mean(), rel=0.01)
    assert got.std() == pytest.approx(ref.std(), rel=0.03)
    assert got.max() == pytest.approx(ref.max(), rel=0.05)
    assert got.min() == pytest.approx(ref.min(), rel=0.05)


def test_the_co_simulation_sees_the_flexibility_the_monolithic_3d_solver_sees(runs, planar_cosims):
    """What making the rods flexible does to the force, planar line co-simulated against 3D line
    monolithic (their lines differ by ~1 % in mean over these first 30 m, the same for the rigid
    twin, so the flexibility is compared as flexible minus twin). Whole EN line: sigma x1.031 on
    the fast catenary, x1.039 monolithic (docs/flexible-bodies.md)."""
    mono_f, mono_t = runs["flexible"][0].total_force("multibody"), runs["rigid twin"][0].total_force("multibody")
    co_f, co_t = planar_cosims["fast_cosim"], planar_cosims["fast_cosim twin"]
    d_mono, d_co = mono_f.mean() - mono_t.mean(), co_f.mean() - co_t.mean()
    r_mono, r_co = mono_f.std() / mono_t.std(), co_f.std() / co_t.std()
    print(f"flexible - twin: mean {d_co:+.2f} N co-simulated, {d_mono:+.2f} N monolithic 3D; "
          f"sigma x{r_co:.4f} / x{r_mono:.4f}")
    assert d_co == pytest.approx(d_mono, abs=0.0025 * mono_t.mean())
    assert r_co == pytest.approx(r_mono, rel=0.05)


def _frf_pair(f):
    model = load_simulation(STUDY).pantographs[0].model
    return frf(model, f).dynamic_stiffness, frf(rigid_twin(model), f).dynamic_stiffness


def test_frf_of_the_flexible_pantograph_follows_its_rigid_twin_from_10_to_20_hz():
    k_flex, k_rigid = _frf_pair(np.array([10.0, 20.0]))
    print("|K| flexible", np.abs(k_flex).round(1), "rigid twin", np.abs(k_rigid).round(1))
    assert np.abs(k_flex) == pytest.approx(np.abs(k_rigid), rel=0.05)


def test_frf_of_the_flexible_pantograph_follows_its_rigid_twin_at_2_and_5_hz():
    """Below the rods' bending the tie rod acts as a bar (measured: -0.4 % / -1.4 % in |K|). With
    the floating frame clamped to the rod's base eye it had been an xfail (|K| -17 % / +64 %: the
    rod's tension, ~2.87 kN, above the 3 EI / L^2 = 2.85 kN that frame could carry;
    tests/pantograph/test_flexible_rod_axial.py)."""
    k_flex, k_rigid = _frf_pair(np.array([2.0, 5.0]))
    print("K flexible", np.round(k_flex, 1), "rigid twin", np.round(k_rigid, 1))
    assert np.abs(k_flex) == pytest.approx(np.abs(k_rigid), rel=0.05)
    assert np.all(np.abs(k_flex - k_rigid) <= 0.05 * np.abs(k_rigid))   # the phase too (measured 0.6 % / 1.5 %)


def _with_modes(model, n: int):
    """The pantograph with every flexible body reduced to ``n`` fixed-interface modes."""
    return replace(model, bodies=tuple(replace(b, flexible=replace(b.flexible, modes=n)) if b.flexible else b
                                       for b in model.bodies))


def test_strip_frf_changes_by_less_than_2_percent_from_8_to_16_modes():
    """Mode-count convergence over 0.5-40 Hz (here 2-40 Hz): the rods' 9th-16th fixed-interface modes
    lie above 1 kHz, and the interface (static) modes carry the quasi-static response below them."""
    model = load_simulation(STUDY).pantographs[0].model
    f = np.array([2.0, 5.0, 10.0, 20.0, 40.0])
    k8 = frf(_with_modes(model, 8), f).dynamic_stiffness
    k16 = frf(_with_modes(model, 16), f).dynamic_stiffness
    change = np.abs(k16 - k8) / np.abs(k8)
    print("|K| 8 modes", np.abs(k8).round(1), "largest change to 16 modes", change.max())
    assert change.max() < 0.02
