"""A flexible pantograph starts settled (pantograph/multibody.py::static_states): its linkage is
solved statically from its rigid twin's equilibrium, so the Craig-Bampton bodies start deformed
under their weight and the joint forces, and the pressure loop's chamber at the settled stroke.

- Held at its working height (strips held, nothing driven, the pressure loop running), the partially
  flexible pantograph's strip force stays at its static force (within 0.5 %, measured 1e-9), while
  started undeformed at the twin's pose (before) it left by 40 % within 20 ms; the static residual
  is reported and small.
- On the EN line at 300 km/h, with each solver that runs flexible pantographs (monolithic 3D,
  cosim, fast_cosim), the contact force over the first 20 ms follows its rigid twin's (each about
  its own static force, which the flexibility changes by -0.3 %) within 1 % of the static force
  (measured 0.45-0.57 %: what is left is the flexible linkage's own dynamics, whose FRF differs from
  the twin's by up to 10 % near 4 Hz), and starts at it.

Reduced-model builds of four bodies (minutes on a first run, then cached) and six short runs: the
extended tier."""
from dataclasses import replace

import numpy as np
import pytest

from pantocat.config.pantograph import load_pantograph
from pantocat.config.simulation import load_simulation, with_mode
from pantocat.pantograph import mean_contact_force
from pantocat.pantograph import multibody as mb
from pantocat.pantograph.flexible_body import rigid_twin
from pantocat.solver.registry import simulate
from pantocat.studies import frf as rig
from tests.conftest import MODELS, STUDIES

pytestmark = pytest.mark.extended

PARTIAL = MODELS / "pantographs" / "generic-highspeed-multibody-flexible-partial.yaml"
FIRST = 0.020   # s


def _held_force(model, settled: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Time (s) and total strip force (N) with the strips held at the nominal height for 0.3 s."""
    if not settled:   # the start before: undeformed at the rigid twin's equilibrium
        twin_only = mb.static_states
        mb.static_states = lambda layout: (twin_only(layout)[0],) * 2
    try:
        r = rig.build_rig(model, model.roof_height + model.nominal_working_height, 0.0, lambda t: 0.0)
    finally:
        if not settled:
            mb.static_states = twin_only
    r.mbs.SolveDynamic(rig.rig_settings(0.3, 0.002))
    data = [r.mbs.GetSensorStoredData(s) for s in r.force_sensors]
    return data[0][:, 0], sum(d[:, 1] for d in data)   # after a dynamic solve: the strips' push


def test_a_held_flexible_pantograph_stays_at_its_static_force():
    model = load_pantograph(PARTIAL)
    layout = mb.plan_layout(model, x0=0.0, speed=0.0, dimensions=3,
                            head_height=model.roof_height + model.nominal_working_height)
    twin, own = mb.static_states(layout)
    static = sum(own.strip_forces)
    t, f = _held_force(model)
    t_old, f_old = _held_force(model, settled=False)
    print(f"static {static:.3f} N (twin {sum(twin.strip_forces):.3f} N), residual {own.residual:.2e}, "
          f"{own.iterations} Newton steps; held: largest change {np.max(np.abs(f / static - 1)):.1e}; "
          f"started at the twin's pose: {np.max(np.abs(f_old[t <= FIRST] / static - 1)):.1%} within 20 ms")
    assert own.residual < 1e-6
    assert static == pytest.approx(mean_contact_force(model, 0.0), rel=1e-9)
    assert np.max(np.abs(f / static - 1)) < 0.005
    assert np.max(np.abs(f_old[t_old <= FIRST] / static - 1)) > 0.05   # what the settled start removed


@pytest.fixture(scope="module")
def first_steps():
    model = load_pantograph(PARTIAL)
    out = {}
    for study, mode in (("en50318-300kmh-multibody-flexible-3d.yaml", "monolithic"),
                        ("en50318-300kmh-multibody-flexible-3d.yaml", "cosim"),
                        ("en50318-300kmh-multibody-flexible-fast.yaml", "fast_cosim")):
        cfg = load_simulation(STUDIES / study)
        cfg = replace(cfg, distance=3.0, solver=with_mode(cfg.solver, mode), output=replace(cfg.output, solution_file=False),
                      analysis=replace(cfg.analysis, section=(10.0, 13.0)))
        for name, m in (("flexible", model), ("twin", rigid_twin(model))):
            run = replace(cfg, pantographs=(replace(cfg.pantographs[0], model=m, start=10.0),))
            r = simulate(run)
            sel = r.time <= FIRST + 1e-9
            out[mode, name] = (r.total_force("multibody")[sel], mean_contact_force(m, cfg.speed))
    return out


@pytest.mark.parametrize("mode", ["monolithic", "cosim", "fast_cosim"])
def test_the_run_starts_at_the_static_force_and_follows_the_rigid_twin(first_steps, mode):
    (ff, sf), (ft, st) = first_steps[mode, "flexible"], first_steps[mode, "twin"]
    gap = np.max(np.abs((ff - sf) - (ft - st))) / sf
    print(f"{mode}: static {sf:.2f} N (twin {st:.2f} N), F(0) {ff[0]:.2f} N; first 20 ms about the static force: "
          f"largest difference to the twin {gap:.2%}")
    assert ff[0] == pytest.approx(sf, rel=0.005)
    assert gap < 0.01   # measured 0.45 % (monolithic, cosim), 0.57 % (fast_cosim): the FRFs differ (docs)
