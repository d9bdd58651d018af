"""The 3D choice in simulation files and the 3D-only data of catenary and pantograph files."""
import pytest
import yaml

from pantocat.config.catenary import load_catenary
from pantocat.config.simulation import load_simulation
from pantocat.errors import ConfigError
from tests.conftest import run_cli
from tests.conftest import MODELS, STUDIES


def files(tmp_path, sim=None, cat=None, panto=None, study="en50318-300kmh-3d.yaml") -> str:
    """A copy of a shipped study with its catenary and pantograph files; each dict is edited in place
    by the given function."""
    d = yaml.safe_load((STUDIES / study).read_text())
    c = yaml.safe_load((MODELS / "catenaries" / "en50318-2002.yaml").read_text())
    p = yaml.safe_load((MODELS / "pantographs" / "en50318-2mass.yaml").read_text())
    for data, fn in ((d, sim), (c, cat), (p, panto)):
        if fn:
            fn(data)
    (tmp_path / "cat.yaml").write_text(yaml.safe_dump(c))
    (tmp_path / "panto.yaml").write_text(yaml.safe_dump(p))
    d["catenary"] = str(tmp_path / "cat.yaml")
    d["pantographs"][0]["model"] = str(tmp_path / "panto.yaml")
    f = tmp_path / "sim.yaml"
    f.write_text(yaml.safe_dump(d))
    return str(f)


def error(tmp_path, **kw) -> str:
    with pytest.raises(ConfigError) as exc:
        load_simulation(files(tmp_path, **kw))
    return str(exc.value)


def test_default_is_planar_and_3d_only_data_is_noted():
    cfg = load_simulation(STUDIES / "en50318-300kmh.yaml")
    assert cfg.dimensions == 2
    assert len(cfg.notes) == 1 and "3D-only data ignored" in cfg.notes[0]
    for key in ("stagger", "steady_arms.lateral_stiffness", "strips[0].length", "horns"):
        assert key in cfg.notes[0]


def test_the_3d_study_differs_from_the_planar_one_only_in_dimensions():
    a = yaml.safe_load((STUDIES / "en50318-300kmh.yaml").read_text())
    b = yaml.safe_load((STUDIES / "en50318-300kmh-3d.yaml").read_text())
    assert b.pop("dimensions") == 3
    a.pop("name"), b.pop("name")
    assert a == b
    cfg = load_simulation(STUDIES / "en50318-300kmh-3d.yaml")
    assert cfg.dimensions == 3 and cfg.notes == ()


def test_alternating_stagger_and_a_list_per_support():
    m = load_catenary(MODELS / "catenaries" / "en50318-2002.yaml")
    assert m.lateral.contact_wire == (0.2, -0.2) * 5 + (0.2,)
    assert m.lateral.messenger_wire == m.lateral.contact_wire  # follows the CW unless given


def test_messenger_stagger_may_differ(tmp_path):
    zs = [f"{0.3 if i % 2 else -0.3} m" for i in range(11)]

    def cat(c):
        c["stagger"]["messenger_wire"] = {"at_supports": ["0 m"] * 11, "provenance": "assumed"}
        c["stagger"]["contact_wire"] = {"at_supports": zs, "provenance": "assumed", "source": "test"}
    cfg = load_simulation(files(tmp_path, cat=cat))
    assert cfg.catenary.lateral.messenger_wire == (0.0,) * 11
    assert cfg.catenary.lateral.contact_wire[:2] == (-0.3, 0.3)


def test_stagger_list_of_the_wrong_length(tmp_path):
    msg = error(tmp_path, cat=lambda c: c["stagger"].update(
        contact_wire={"at_supports": ["0.2 m", "-0.2 m"], "provenance": "assumed"}))
    assert "cat.yaml: stagger.contact_wire.at_supports: expected one value per support: 11 values for 10 spans, got 2" in msg


def test_stagger_beyond_the_working_length(tmp_path):
    msg = error(tmp_path, cat=lambda c: c["stagger"]["contact_wire"]["alternating"].update(value="0.6 m"))
    assert "cat.yaml: stagger: contact wire stagger +0.6 m at support 1 lies beyond the working length" in msg
    assert "allowed |stagger| <= 0.55 m" in msg
    # the same files run in 2D: the stagger is ignored there
    assert load_simulation(files(tmp_path, sim=lambda d: d.update(dimensions=2),
                                 cat=lambda c: c["stagger"]["contact_wire"]["alternating"].update(value="0.6 m")))


def test_strip_without_length_in_3d(tmp_path):
    msg = error(tmp_path, panto=lambda p: p["strips"][0].pop("length"))
    assert "panto.yaml: strips[0].length: dimensions: 3 needs the working length of strip 'head'" in msg


def test_bad_dimensions_and_3d_refusals(tmp_path):
    assert "sim.yaml: dimensions: got 4; allowed values: 2" in error(tmp_path, sim=lambda d: d.update(dimensions=4))
    # every shipped solver has a 3D model (a planar-only one is refused: the test below)
    assert load_simulation(files(tmp_path, sim=lambda d: d["solver"].update(mode="fast_cosim"))).dimensions == 3


def test_multibody_strip_without_length_in_3d_is_refused(tmp_path):
    d = yaml.safe_load((STUDIES / "en50318-300kmh-multibody-3d.yaml").read_text())
    d["catenary"] = str(MODELS / "catenaries" / "en50318-2002.yaml")
    p = yaml.safe_load((MODELS / "pantographs" / "generic-highspeed-multibody.yaml").read_text())
    p["head"]["strips"][1].pop("length")
    (tmp_path / "mb-panto.yaml").write_text(yaml.safe_dump(p))
    d["pantographs"][0]["model"] = str(tmp_path / "mb-panto.yaml")
    f = tmp_path / "mb.yaml"
    f.write_text(yaml.safe_dump(d))
    with pytest.raises(ConfigError) as exc:
        load_simulation(f)
    assert "mb-panto.yaml: head.strips[1].length: dimensions: 3 needs the working length of strip 'rear'" in str(exc.value)
    assert load_simulation(STUDIES / "en50318-300kmh-multibody-3d.yaml").dimensions == 3


@pytest.fixture
def planar_only_solver():
    """A solver with a planar model only, registered as a plug-in would be: every shipped solver runs
    3D, so without it the refusal would have nothing to refuse. The table as it was afterwards."""
    from pantocat.config.solvers import SOLVERS, SolverCost, SolverSpec
    from pantocat.solver.registry import register_solver

    saved = dict(SOLVERS)
    register_solver(SolverSpec("planar_only", "", "a toy with a planar model only", SolverCost({2: 2}, 150.0, 5e3, 1e-7),
                               dimensions=(2,), friction=False, solution_file=False), planar=object())
    yield "planar_only"
    SOLVERS.clear()
    SOLVERS.update(saved)


def test_multibody_in_3d_with_a_planar_only_solver_is_refused(tmp_path, planar_only_solver):
    from pantocat.config.solvers import SOLVERS

    d = yaml.safe_load((STUDIES / "en50318-300kmh-multibody-3d.yaml").read_text())
    d["catenary"] = str(MODELS / "catenaries" / "en50318-2002.yaml")
    d["pantographs"][0]["model"] = str(MODELS / "pantographs" / "generic-highspeed-multibody.yaml")
    d["solver"]["mode"] = planar_only_solver
    f = tmp_path / "mb.yaml"
    f.write_text(yaml.safe_dump(d))
    with pytest.raises(ConfigError) as exc:
        load_simulation(f)
    with_3d = " or ".join(f"'{s.name}'" for s in SOLVERS.values() if 3 in s.dimensions)
    assert "'fast_cosim'" in with_3d and "'planar_only'" not in with_3d
    assert f"dimensions: 3 runs with solver mode {with_3d} only; mode 'planar_only' keeps the planar model" \
        in str(exc.value)


def test_lateral_input_of_a_pantograph(tmp_path):
    cfg = load_simulation(files(tmp_path, sim=lambda d: d["pantographs"][0].update(
        lateral={"offset": "0.1 m", "sway": {"amplitude": "0.05 m", "frequency": "0.5 Hz"}})))
    lat = cfg.pantographs[0].lateral
    assert lat.at(0.0) == pytest.approx(0.1) and lat.at(0.5) == pytest.approx(0.15)


def test_bad_3d_input_through_the_cli_exits_2_and_writes_nothing(tmp_path):
    f = files(tmp_path, panto=lambda p: p["strips"][0].pop("length"))
    r = run_cli("run", f, "--out", str(tmp_path / "o"), cwd=tmp_path)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert "panto.yaml: strips[0].length" in r.stderr
    assert not (tmp_path / "o").exists()


def test_the_planar_note_lands_in_resolved_config():
    from pantocat.studies.run import resolved_configuration

    r = resolved_configuration(load_simulation(STUDIES / "en50318-300kmh.yaml"))
    assert r["dimensions"] == 2 and "3D-only data ignored" in r["notes"][0]
    r3 = resolved_configuration(load_simulation(STUDIES / "en50318-300kmh-3d.yaml"))
    assert r3["dimensions"] == 3 and r3["notes"] == []
