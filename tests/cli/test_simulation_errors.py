"""Bad simulation input: one message naming file and key, exit code 2, no traceback, no results."""
import pytest
import yaml

from pantocat.config.simulation import load_simulation
from pantocat.errors import ConfigError
from tests.conftest import run_cli
from tests.conftest import MODELS, STUDIES


def sim(tmp_path, **changes) -> str:
    d = yaml.safe_load((STUDIES / "en50318-300kmh.yaml").read_text())
    d["catenary"] = str(MODELS / "catenaries" / "en50318-2002.yaml")
    d["pantographs"][0]["model"] = str(MODELS / "pantographs" / "en50318-2mass.yaml")
    for path, value in changes.items():
        node = d
        keys = path.split(".")
        for k in keys[:-1]:
            node = node[int(k)] if isinstance(node, list) else node[k]
        node[keys[-1]] = value
    f = tmp_path / "sim.yaml"
    f.write_text(yaml.safe_dump(d))
    return str(f)


@pytest.mark.parametrize("changes, expected", [
    ({"pantographs.0.model": "no-such-pantograph.yaml"}, "pantographs[0].model: pantograph file 'no-such-pantograph.yaml' not found"),
    ({"pantographs.0.start": "700 m"}, "pantographs[0].start: 700 m is outside the line (0 to 600 m)"),
    ({"speed": 300}, "speed: needs a unit, e.g. '300 m/s'"),
    ({"speed": "450 km/h"}, "speed: 450 km/h is at or above the contact wire's wave speed"),
    ({"solver.time_step": "0 ms"}, "solver.time_step: must be > 0 s"),
    ({"solver.integrator": "euler"}, "solver.integrator: got 'euler'; allowed values: generalized_alpha, newmark"),
    ({"speeed": "300 km/h"}, "unknown key 'speeed'"),
    ({"solver.mode": "explicit"}, "solver.mode: got 'explicit'; allowed values: monolithic, cosim, fast, fast_cosim"),
    ({"solver.mode": "fast", "pantographs.0.model": str(MODELS / "pantographs" / "generic-highspeed-multibody.yaml")},
     "solver.mode: mode 'fast' takes lumped pantographs only; pantograph 'pantograph' is 'multibody' "
     "(use mode 'monolithic' or 'cosim' or 'fast_cosim')"),
    ({"solver.mode": "fast", "contact.friction": 0.2}, "solver.mode: mode 'fast' has no along-track motion"),
    ({"solver.mode": "fast", "solver.wire_model": "ancf"}, "solver.wire_model: mode 'fast' integrates the tensioned_beam"),
    ({"solver.mode": "linear", "contact.friction": 0.2}, "solver.mode: mode 'fast' has no along-track motion"),
    ({"solver.mode": "cosim", "solver.wire_model": "tensioned_beam"},
     "solver.wire_model: mode 'cosim' integrates the ancf wires; use mode 'monolithic' or 'fast' or 'fast_cosim' for "
     "'tensioned_beam'"),
    ({"distance": "60 m"}, "distance: pantograph 'pantograph' runs from 10 m to 70 m and never enters the analysis "
     "section (240 m to 360 m)"),
    ({"solver.wire_model": "string"}, "solver.wire_model: got 'string'; allowed values: ancf, tensioned_beam"),
])
def test_bad_simulation_input(tmp_path, changes, expected):
    with pytest.raises(ConfigError) as exc:
        load_simulation(sim(tmp_path, **changes))
    assert "sim.yaml" in str(exc.value) and expected in str(exc.value)


def test_bad_input_through_the_cli_exits_2_and_writes_nothing(tmp_path):
    r = run_cli("run", sim(tmp_path, speed="300 kmh/s"), "--out", str(tmp_path / "o"), cwd=tmp_path)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert "sim.yaml: speed:" in r.stderr
    assert not (tmp_path / "o").exists()


def test_diverging_solver_says_when_where_and_what_to_try(tmp_path):
    # a contact 10^6 times too stiff for a 20 ms step: the implicit solver cannot follow it
    f = sim(tmp_path, **{"solver.time_step": "20 ms", "distance": "30 m", "speed": "60 km/h",
                         "analysis.section": ["15 m", "35 m"],
                         "catenary": str(MODELS / "catenaries" / "tram-trolley-30m.yaml"),
                         "contact.stiffness": {"value": "5e10 N/m", "provenance": "assumed"}})
    r = run_cli("run", f, "--out", str(tmp_path / "o"), cwd=tmp_path)
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    assert "diverged at t =" in r.stderr and "x =" in r.stderr and "Try a smaller solver.time_step" in r.stderr
    assert not (tmp_path / "o" / "summary.json").exists()


@pytest.mark.parametrize("changes, key", [
    ({"solver.element_length": "1 mm"}, "solver.element_length"),   # ~4.8 million ANCF coordinates
    ({"solver.time_step": "0.5 us"}, "solver.time_step"),            # 8.6 million steps of 10 000 coordinates
])
def test_a_run_too_big_for_this_machine_is_refused_with_the_estimate_and_the_key(tmp_path, changes, key):
    r = run_cli("run", sim(tmp_path, **changes), "--out", str(tmp_path / "o"), cwd=tmp_path)
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    assert f"sim.yaml: {key}:" in r.stderr and "coordinates" in r.stderr and "--force" in r.stderr
    assert not (tmp_path / "o").exists()
