"""``pantocat check`` reports what the commands that run a file report, and no more: on every broken
file, the same problems (file, key) as ``pantocat run`` (a model file: run in a simulation that
names it), ``sweep``, ``optimise`` or ``validate`` raise before they would simulate. The commands
are called as the CLI calls them, with the simulation itself replaced by a stop."""
from __future__ import annotations

import subprocess
import sys

import pytest
import yaml

from pantocat import cli
from pantocat.errors import ConfigError
from pantocat.studies.check import check_file, kind_of
from tests.conftest import ROOT
from tests.config.test_file_schemas import BAD, SHIPPED


class Stopped(Exception):
    """The command got past reading its files: it would simulate now."""


def _stop(*args, **kwargs):
    raise Stopped


def _stop_run(cfg, *args, **kwargs):
    from pantocat.solver.cost import check_cost

    check_cost(cfg)   # what run_to_folder refuses before it simulates
    raise Stopped


@pytest.fixture
def stopped(monkeypatch):
    import pantocat.post.figure_process as figure_process
    import pantocat.studies.optimise as optimise
    import pantocat.studies.run as run
    import pantocat.studies.sweep as sweep
    import pantocat.studies.validation as validation

    monkeypatch.setattr(run, "run_to_folder", _stop_run)
    monkeypatch.setattr(figure_process, "worth_figure_processes", lambda cfg: False)
    monkeypatch.setattr(sweep, "run_sweep", _stop)
    monkeypatch.setattr(optimise, "optimise", _stop)
    monkeypatch.setattr(validation, "run_validation", _stop)


def _wrapped(path, kind: str, folder) -> str:
    """A simulation that runs the model file ``path``."""
    sim = {"catenary": "en50318-2002", "pantographs": [{"model": "en50318-2mass", "start": "10 m"}],
           "speed": "250 km/h"}
    if kind == "catenary":
        sim["catenary"] = str(path)
    else:
        sim["pantographs"][0]["model"] = str(path)
    target = folder / f"run-{path.name}"
    target.write_text(yaml.safe_dump(sim))
    return str(target)


def command_problems(path, kind: str, folder) -> set[tuple[str, str]]:
    """(file, key) of what the command running ``path`` reports before it would simulate."""
    out = str(folder / "out")
    argv = {"sweep": ["sweep", str(path), "--workers", "0", "--out", out],
            "optimisation": ["optimise", str(path), "--workers", "0", "--out", out],
            "validation": ["validate", str(path), "--workers", "0", "--out", out]}.get(kind)
    if argv is None:
        argv = ["run", _wrapped(path, kind, folder) if kind in ("catenary", "pantograph") else str(path), "--out", out]
    args = cli.build_parser().parse_args(argv)
    try:
        args.func(args)
    except Stopped:
        return set()
    except ConfigError as exc:   # a model file's own problems, not its wrapper's
        return {(p.file, p.path) for p in exc.problems if not p.file.startswith(str(folder / "run-"))}
    raise AssertionError(f"{argv} neither stopped nor refused")


def _kind(path) -> str:
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError:
        return "simulation"   # what a user would run it as
    return kind_of(data) if isinstance(data, dict) else "simulation"


@pytest.mark.parametrize("path", BAD, ids=lambda p: p.name)
def test_check_reports_what_the_command_reports(path, tmp_path, stopped):
    checked = {(p.file, p.path) for p in check_file(path).problems}
    assert checked == command_problems(path, _kind(path), tmp_path)


def test_check_names_every_problem_of_a_file_at_once():
    result = check_file(ROOT / "tests" / "data" / "bad-check" / "catenary-many-problems.yaml")
    keys = {p.path for p in result.problems}
    assert {"type", "colour", "contact_wire.tension"} <= keys
    allowed = next(p.message for p in result.problems if p.path == "type")
    assert "simple, trolley" in allowed


def _cli(*argv, cache, cwd=ROOT) -> subprocess.CompletedProcess:
    """``pantocat ARGV`` in its own process, its cache folder ``cache``."""
    env = {"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin", "PANTOCAT_CACHE": str(cache)}
    return subprocess.run([sys.executable, "-m", "pantocat", *argv], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=300)


def test_check_exits_2_with_every_file_named_and_no_traceback(tmp_path):
    bad = ROOT / "tests" / "data" / "bad-check"
    done = _cli("check", str(ROOT / "studies" / "en50318-300kmh.yaml"), str(bad / "simulation-many-problems.yaml"),
                str(bad / "not-yaml.yaml"), cache=tmp_path / ".cache", cwd=tmp_path)
    assert done.returncode == 2, done.stderr
    assert "Traceback" not in done.stdout + done.stderr
    assert "en50318-300kmh.yaml: ok (simulation)" in done.stdout
    assert "simulation-many-problems.yaml: 3 problems" in done.stdout
    assert "dimensions: got 4; allowed values: 2" in done.stdout
    assert "not-yaml.yaml: 1 problem" in done.stdout


def test_check_summarises_a_line_a_pantograph_and_a_run(tmp_path):
    done = _cli("check", "models/catenaries/en50318-2002.yaml", "models/pantographs/generic-highspeed-multibody-bushings.yaml",
                "studies/en50318-300kmh.yaml", "studies/realtime-en50318-300kmh.yaml", cache=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    out = done.stdout
    assert "simple line, 10 spans (10 x 60 m), 600 m" in out
    assert "contact wire 20 kN, 1.35 kg/m" in out and "messenger 16 kN" in out
    assert "variant of generic-highspeed-multibody.yaml" in out
    assert "5 bodies (32.0 kg), 7 joints" in out
    assert "300 km/h" in out and "solver monolithic" in out and "estimated cost" in out
    assert "realtime: 1000 Hz (1 ms steps), rig measures the force" in out


def test_check_reads_every_shipped_file_then_one_of_each_kind_alone(tmp_path):
    """As the user runs it: every shipped file in one process (it fills the cache folder), then one
    process per file for one file of each kind (line, pantograph, simulation, study). Its time (the
    2 s figure) is measured by benchmarks/check_times.py, not asserted here: a timed unit test fails
    on a loaded machine, not on slow code."""
    done = _cli("check", *map(str, SHIPPED), cache=tmp_path, cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    alone = [next(p for p in SHIPPED if p.parent.name == "catenaries"),
             next(p for p in SHIPPED if p.parent.name == "pantographs"),
             next(p for p in SHIPPED if p.name == "en50318-300kmh.yaml"),
             next(p for p in SHIPPED if p.name == "switch-map.yaml")]
    for path in alone:
        done = _cli("check", str(path), cache=tmp_path, cwd=tmp_path)
        assert done.returncode == 0, done.stdout + done.stderr


def test_new_writes_a_template_check_sends_back_until_every_value_has_its_provenance(tmp_path):
    mine = tmp_path / "my-line.yaml"
    done = _cli("new", "catenary", "--from", "en50318-2002", "--out", str(mine), cache=tmp_path, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    text = mine.read_text()
    assert text.startswith("# yaml-language-server: $schema=")
    assert "tension: {value: 20 kN, provenance: TODO" in text and "# tension held by the tensioning device" in text
    todo = text.count("provenance: TODO")
    checked = check_file(mine)
    assert len(checked.problems) == todo > 20
    assert all(p.path.endswith("provenance") for p in checked.problems)
    mine.write_text(text.replace("provenance: TODO", "provenance: assumed"))
    assert not check_file(mine).problems
    again = _cli("new", "catenary", "--from", "en50318-2002", "--out", str(mine), cache=tmp_path, cwd=tmp_path)
    assert again.returncode == 2 and "exists" in again.stderr


def test_new_writes_a_variant_pantograph_whole():
    from pantocat.studies.template import template

    text = template("pantograph", "generic-highspeed-multibody-bushings", "p.yaml")
    assert "variant_of" not in text
    assert "bushing:" in text and "actuation:" in text   # the variant's change and its base's keys


def test_schema_prints_a_schema_and_the_reference(tmp_path):
    done = _cli("schema", "catenary", cache=tmp_path)
    assert done.returncode == 0
    assert (ROOT / "pantocat" / "schemas" / "catenary.schema.json").read_text() == done.stdout
    md = _cli("schema", "--markdown", cache=tmp_path)
    assert md.stdout == (ROOT / "docs" / "file-reference.md").read_text()
