"""Sweeps with fast-solver cases stepped together (``batch``): each case's result is its single
run's, and an interrupted batched sweep resumes without losing or repeating a finished case."""
from dataclasses import replace

import pytest

from pantocat.cli import main
from pantocat.config.simulation import ContactLaw, load_simulation
from pantocat.errors import ConfigError
from pantocat.solver import fast_batch
from pantocat.studies.sweep import Case, Sweep, load_sweep, run_sweep
from tests.conftest import STUDIES, write_yaml


def _sweep(batch: int) -> Sweep:
    base = load_simulation(STUDIES / "en50318-300kmh-fast.yaml")
    base = replace(base, distance=30.0, analysis=replace(base.analysis, section=(15.0, 40.0)),
                   output=replace(base.output, files="statistics"))
    cfgs = [base.with_changes(speed=v / 3.6) for v in (220, 260, 300)]
    cfgs.append(base.with_changes(speed=280 / 3.6, contact=ContactLaw(stiffness=8e4)))  # same S: the law is not in it
    cases = tuple(Case(f"case{i}", {"speed": f"{c.speed * 3.6:.0f} km/h"}, c) for i, c in enumerate(cfgs))
    return Sweep("batched", "inline", cases, "speed", tuple(c.speed for c in cfgs), batch)


@pytest.fixture
def calls(monkeypatch):
    """The sizes of the groups run_batch stepped."""
    sizes = []
    real = fast_batch.run_batch
    monkeypatch.setattr(fast_batch, "run_batch", lambda cfgs, *a: sizes.append(len(cfgs)) or real(cfgs, *a))
    return sizes


def _stats(result):
    return [c["pantographs"][0]["stats"] for c in result["cases"]]


def test_a_batched_sweep_gives_each_case_its_single_run(tmp_path, calls):
    one = run_sweep(_sweep(1), tmp_path / "one")
    assert calls == []
    batched = run_sweep(_sweep(3), tmp_path / "three")
    assert calls == [3]  # four compatible cases in batches of up to 3 (the fourth alone: its own run)
    for a, b in zip(_stats(one), _stats(batched)):
        for key in ("mean_N", "std_N", "max_N", "min_N"):
            assert b[key] == pytest.approx(a[key], rel=1e-10, abs=0)
    assert len({s["std_N"] for s in _stats(batched)}) == 4


def test_an_interrupted_batched_sweep_reruns_only_its_unfinished_cases(tmp_path, calls):
    sweep, out = _sweep(4), tmp_path / "out"
    first = run_sweep(sweep, out)
    for i in (1, 3):  # killed before these two cases' summaries were written
        (out / first["cases"][i]["folder"] / "summary.json").unlink()
    calls.clear()
    again = run_sweep(sweep, out)
    assert calls == [2]
    assert [c["resumed"] for c in again["cases"]] == [True, False, True, False]
    assert _stats(again) == _stats(first)
    calls.clear()
    assert [c["resumed"] for c in run_sweep(sweep, out)["cases"]] == [True] * 4 and calls == []


@pytest.mark.parametrize("value", ["0", "2.5", "'four'", "true", "65"])
def test_a_bad_batch_names_file_key_and_allowed_values(tmp_path, value):
    f = write_yaml(tmp_path / "bad-batch.yaml", f"name: bad\nsimulation: {STUDIES / 'en50318-300kmh-fast.yaml'}\n"
                                                 f"sweep: {{speed: [200 km/h]}}\nbatch: {value}\n")
    with pytest.raises(ConfigError) as exc:
        load_sweep(f)
    assert "bad-batch.yaml" in str(exc.value) and "batch: expected a whole number of cases from 1 to 64" in str(exc.value)


def test_a_bad_batch_flag_exits_2(tmp_path, capsys):
    assert main(["sweep", "sweep-speed-fast", "--batch", "0", "--workers", "0", "--out", str(tmp_path)]) == 2
    assert "--batch: expected 1 to 64 cases, got 0" in capsys.readouterr().err
    assert not any(tmp_path.iterdir())


def test_batches_on_two_dask_workers_give_the_in_process_results(tmp_path):
    from pantocat.studies.engine import Engine

    here = run_sweep(_sweep(2), tmp_path / "here")
    with Engine(None, 2) as engine:
        there = run_sweep(_sweep(2), tmp_path / "there", engine=engine)
    assert _stats(there) == _stats(here)
