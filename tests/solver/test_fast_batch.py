"""Cases stepped together (solver/fast_batch.py): each case's result is its own single run's."""
from dataclasses import replace

import numpy as np

from pantocat.config.simulation import ContactLaw, load_simulation
from pantocat.post.summary import summarize
from pantocat.solver import fast, fast_batch
from pantocat.solver.scaffold import RunScaffold
from tests.conftest import STUDIES
from tests.solver.test_fast_kernel import _short_line


def _with_model(cfg, **changes):
    pl = cfg.pantographs[0]
    return replace(cfg, pantographs=(replace(pl, model=replace(pl.model, **changes)),))


def _cases():
    cfg = _short_line(load_simulation(STUDIES / "en50318-300kmh-fast.yaml"))
    cfg = replace(cfg, distance=45.0, analysis=replace(cfg.analysis, section=(20.0, 50.0)))
    head = cfg.pantographs[0].model.masses[0]
    return [cfg,
            cfg.with_changes(speed=250 / 3.6),  # other strip path, aerodynamic force, duration
            _with_model(cfg.with_changes(speed=320 / 3.6, contact=ContactLaw(stiffness=8e4)),
                        static_uplift=cfg.pantographs[0].model.static_uplift * 1.2),
            _with_model(cfg, masses=(replace(head, mass=head.mass * 1.3),) + cfg.pantographs[0].model.masses[1:])]


def test_a_batch_gives_each_case_its_single_run():
    cfgs = _cases()
    batch = fast_batch.run_batch(cfgs)
    assert [r.info["batch"]["cases"] for r in batch] == [3, 3, 3, 1]  # another head mass: another S
    for cfg, got in zip(cfgs, batch):
        alone = fast.run(cfg, RunScaffold(cfg))
        assert got.steps == alone.steps and got.newton_iterations == alone.newton_iterations
        for a, b in zip(got.strips, alone.strips):
            scale = np.max(np.abs(b.force))
            assert scale > 50.0
            assert np.max(np.abs(a.force - b.force)) <= 1e-10 * scale
            assert np.max(np.abs(a.height - b.height)) <= 1e-12
        s_got, s_alone = summarize(got)["pantographs"][0]["stats"], summarize(alone)["pantographs"][0]["stats"]
        for key in ("mean_N", "std_N", "max_N", "min_N"):
            assert abs(s_got[key] - s_alone[key]) <= 1e-10 * abs(s_alone[key])
    assert len({r.steps for r in batch}) == 3  # different durations ran in one batch


def test_a_diverging_case_fails_alone():
    cfgs = _cases()[:2]
    cfgs[1] = replace(cfgs[1], contact=ContactLaw(stiffness=1e14))  # Newton cannot follow this law
    good, bad = fast_batch.run_batch(cfgs)
    assert good.info["batch"]["cases"] == 2  # the law is not in S: one group
    alone = fast.run(cfgs[0], RunScaffold(cfgs[0]))
    assert np.max(np.abs(good.strips[0].force - alone.strips[0].force)) <= 1e-10 * np.max(np.abs(alone.strips[0].force))
    assert isinstance(bad, Exception) and ("Newton" in str(bad) or "finite" in str(bad))
