"""The cost guards of the expensive builds: a flexible body's mesh (tetrahedra estimated before
Netgen runs), a time-domain FRF (its time steps), an optimisation (budget × per-case estimate)."""
from __future__ import annotations

import numpy as np
import pytest

from pantocat.config.pantograph import load_pantograph
from pantocat.errors import ConfigError
from pantocat.pantograph.build_cost import MAX_TETS, check_bodies, estimate_mesh
from pantocat.studies.frf import DEFAULT_FREQUENCIES
from pantocat.studies.frf_cost import check_frf, frf_steps
from tests.conftest import MODELS

# tetrahedra Netgen made of the shipped bodies (docs/flexible-bodies.md, `pantocat modes`)
MEASURED = {("full", "lower_arm"): 7910, ("full", "upper_arm"): 9003, ("full", "lower_rod"): 21246,
            ("full", "upper_rod"): 23325, ("full", "bow"): 4610, ("rods", "lower_rod"): 21980,
            ("rods", "upper_rod"): 26224}


def _bodies(variant: str) -> dict:
    model = load_pantograph(MODELS / "pantographs" / f"generic-highspeed-multibody-flexible-{variant}.yaml")
    return {b.name: b.flexible for b in model.bodies if b.flexible is not None}


def test_the_tetrahedra_estimate_is_within_a_factor_of_two_of_what_netgen_made():
    for (variant, name), measured in MEASURED.items():
        est = estimate_mesh(_bodies(variant)[name]).tetrahedra
        assert 0.5 < est / measured < 2.0, (variant, name, est, measured)


def test_an_absurd_mesh_size_is_refused_in_seconds_naming_the_body_and_key():
    model = load_pantograph(MODELS.parent / "tests" / "data" / "bad" / "pantograph-flexible-mesh-size-absurd.yaml")
    with pytest.raises(ConfigError) as err:
        check_bodies(model, cached=lambda flex: False)
    text = str(err.value)
    assert "bodies[upper_arm].flexible.mesh_size" in text and "tetrahedra" in text and "--force" in text
    shipped = load_pantograph(MODELS / "pantographs" / "generic-highspeed-multibody-flexible-full.yaml")
    assert all(e.tetrahedra < MAX_TETS for e in check_bodies(shipped, cached=lambda flex: False))


def test_the_frf_steps_follow_the_rigs_schedule():
    # 2 Hz: ramp 0.5 s + settle 1 s + 3 periods of 0.5 s = 3 s at min(0.5 s / 50, 2.5 ms) = 2.5 ms
    assert frf_steps(np.array([2.0])) == 1200
    rigid = load_pantograph(MODELS / "pantographs" / "generic-highspeed-multibody.yaml")
    assert check_frf(rigid, DEFAULT_FREQUENCIES) < 3600
    with pytest.raises(ConfigError) as err:
        check_frf(rigid, np.geomspace(1e-4, 20, 400))
    assert "--min-frequency" in str(err.value)
    assert check_frf(load_pantograph(MODELS / "pantographs" / "en50318-2mass.yaml"), np.geomspace(1e-4, 20, 400)) == 0


def test_a_study_of_weeks_is_refused_naming_the_key_that_lists_its_cases(tmp_path):
    from pantocat.config.simulation import load_simulation
    from pantocat.solver.cost import estimate_cost
    from pantocat.studies.study_cost import MAX_STUDY_TIME_S, check_study
    from tests.conftest import STUDIES

    cfg = load_simulation(STUDIES / "en50318-300kmh.yaml")
    weeks = int(2 * MAX_STUDY_TIME_S / estimate_cost(cfg).run_time_s)
    assert check_study([cfg], 10, 1, tmp_path, "study.yaml", "grid") < MAX_STUDY_TIME_S
    with pytest.raises(ConfigError) as err:
        check_study([cfg], weeks, 1, tmp_path, "study.yaml", "grid", disk=False)
    assert "study.yaml: grid:" in str(err.value) and "more than a week" in str(err.value)
    assert check_study([cfg], weeks, 4, tmp_path, "study.yaml", "grid", disk=False) < MAX_STUDY_TIME_S  # 4 workers


def test_a_reduction_with_more_modes_than_it_can_pay_for_is_refused_naming_the_key():
    """The Craig-Bampton guard: the eigenmodes kept, against the limit and the mesh's coordinates."""
    from dataclasses import replace

    from pantocat.pantograph.build_cost import DOFS_PER_TET, MAX_MODES

    model = load_pantograph(MODELS / "pantographs" / "generic-highspeed-multibody-flexible-partial.yaml")
    body = next(b for b in model.bodies if b.flexible is not None)
    dofs = DOFS_PER_TET * estimate_mesh(body.flexible).tetrahedra
    for modes, refused in ((8, False), (MAX_MODES, dofs // 20 < MAX_MODES), (MAX_MODES + 1, True)):
        bodies = [replace(b, flexible=replace(b.flexible, modes=modes)) if b is body else b for b in model.bodies]
        probe = replace(model, bodies=tuple(bodies) if isinstance(model.bodies, tuple) else bodies)
        if not refused:
            check_bodies(probe, cached=lambda flex: False)
            continue
        with pytest.raises(ConfigError) as err:
            check_bodies(probe, cached=lambda flex: False)
        assert f"bodies[{body.name}].flexible.modes" in str(err.value) and f"{modes} eigenmodes" in str(err.value)
