"""Speed sweeps: each case in its own folder, resumed after an interruption, physics that moves."""
import json

import pytest

from pantocat.errors import ConfigError
from pantocat.studies import run as run_module
from pantocat.studies.sweep import load_sweep, run_sweep, sweep_figure
from tests.conftest import STUDIES, write_yaml


@pytest.fixture(scope="module")
def swept(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep")
    sweep = load_sweep(STUDIES / "sweep-speed-fast.yaml")
    return sweep, out, run_sweep(sweep, out)


def test_speed_sweep_runs_every_case_and_the_force_grows_with_speed(swept):
    sweep, out, result = swept
    assert [round(c["speed_kmh"]) for c in result["cases"]] == [200, 250, 300, 330]
    assert json.loads((out / "sweep.json").read_text())["cases"][2]["pantographs"][0]["std_N"] == \
        pytest.approx(result["cases"][2]["pantographs"][0]["std_N"])
    sigma = [c["pantographs"][0]["std_N"] for c in result["cases"]]
    uplift = [c["uplift_max_mm"] for c in result["cases"]]
    print("\nsigma", [round(s, 2) for s in sigma], "uplift", [round(u, 1) for u in uplift])
    assert sigma == sorted(sigma) and uplift == sorted(uplift)  # faster trains shake the wire more
    for c in result["cases"]:  # force balance at every speed: the mean is the static uplift
        assert c["pantographs"][0]["mean_N"] == pytest.approx(120.0, rel=0.015)
    sweep_figure(result).savefig(out / "sweep.png")
    assert (out / "sweep.png").stat().st_size > 10_000


def test_interrupted_sweep_resumes_without_repeating_finished_cases(swept, monkeypatch):
    sweep, out, first = swept
    (out / first["cases"][1]["folder"] / "summary.json").unlink()  # as if killed while writing case 2
    ran = []
    real = run_module.run_to_folder
    monkeypatch.setattr(run_module, "run_to_folder", lambda cfg, folder, cb=None: ran.append(folder.name) or real(cfg, folder, cb))
    again = run_sweep(sweep, out)
    assert ran == [first["cases"][1]["folder"]]
    assert [c["resumed"] for c in again["cases"]] == [True, False, True, True]
    assert again["cases"][1]["pantographs"][0]["std_N"] == pytest.approx(first["cases"][1]["pantographs"][0]["std_N"])


@pytest.mark.parametrize("sweep, expected", [
    ("{speed: [200 km/h], duration: [1 s]}", "sweep.duration: unknown key 'duration'; allowed keys here: speed"),
    ("{}", "sweep: give exactly one parameter to vary; allowed: speed"),
    ("{speed: [200, 250]}", "sweep.speed"),
    ("{speed: [200 km/h, 500 km/h]}", "sweep.speed: 500 km/h at or above the contact wire's wave speed"),
    ("{speed: []}", "sweep.speed: expected at least one value"),
])
def test_bad_sweep_names_file_and_key(tmp_path, sweep, expected):
    f = write_yaml(tmp_path / "bad-sweep.yaml", f"name: bad\nsimulation: {STUDIES / 'en50318-300kmh-fast.yaml'}\n"
                                                 f"sweep: {sweep}\n")
    with pytest.raises(ConfigError) as exc:
        load_sweep(f)
    assert "bad-sweep.yaml" in str(exc.value) and expected in str(exc.value)


def test_a_sweep_on_two_warm_workers_gives_the_cases_of_one_process(tmp_path):
    """The same cases, statistics only, in this process and on two Dask worker processes (kept
    warm from case to case): equal results."""
    from dataclasses import replace

    from pantocat.config.simulation import load_simulation
    from pantocat.studies.engine import Engine
    from pantocat.studies.sweep import Case, Sweep, run_sweep
    from tests.conftest import STUDIES

    base = load_simulation(STUDIES / "en50318-300kmh-fast.yaml")
    base = replace(base, distance=30.0, analysis=replace(base.analysis, section=(15.0, 40.0)),
                   output=replace(base.output, files="statistics"))
    speeds = (200 / 3.6, 250 / 3.6, 280 / 3.6)
    cases = tuple(Case(f"{v * 3.6:.0f} km/h", {"speed": f"{v * 3.6:.0f} km/h"}, base.with_changes(speed=v))
                  for v in speeds)
    sweep = Sweep("three speeds", "inline", cases, "speed", speeds)
    one = run_sweep(sweep, tmp_path / "one")
    with Engine(None, 2) as engine:
        two = run_sweep(sweep, tmp_path / "two", engine=engine)
    assert [c["pantographs"] for c in one["cases"]] == [c["pantographs"] for c in two["cases"]]
    assert len({c["pantographs"][0]["std_N"] for c in two["cases"]}) == 3  # three different cases
