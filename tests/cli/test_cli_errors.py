"""Bad input through the command line: one clear message, exit code 2, no traceback, no files."""
import yaml

from tests.conftest import MODELS, run_cli


def test_missing_file(tmp_path):
    r = run_cli("static", "no-such-catenary.yaml", "--out", str(tmp_path / "o"), cwd=tmp_path)
    assert r.returncode == 2
    assert "catenary file 'no-such-catenary.yaml' not found" in r.stderr
    assert "en50318-2002" in r.stderr  # lists the shipped models
    assert "Traceback" not in r.stderr
    assert not (tmp_path / "o").exists()


def test_negative_mass(tmp_path):
    d = yaml.safe_load((MODELS / "catenaries" / "en50318-2002.yaml").read_text())
    d["steady_arms"]["mass"]["value"] = "-1 kg"
    f = tmp_path / "neg.yaml"
    f.write_text(yaml.safe_dump(d))
    r = run_cli("static", str(f), "--out", str(tmp_path / "o"), cwd=tmp_path)
    assert r.returncode == 2
    assert "neg.yaml: steady_arms.mass.value: must be >= 0 kg, got -1 kg" in r.stderr
    assert "Traceback" not in r.stderr
    assert not (tmp_path / "o").exists()


def test_static_force_command_writes_the_curve_and_refuses_a_bad_speed(tmp_path):
    r = run_cli("static-force", "generic-highspeed-multibody", "--out", str(tmp_path / "o"), cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert {"static-force.csv", "static-force.png", "linkage.png"} <= {p.name for p in (tmp_path / "o").iterdir()}
    rows = (tmp_path / "o" / "static-force.csv").read_text().splitlines()[1:]
    forces = [float(row.split(",")[1]) for row in rows]
    assert max(forces) / min(forces) - 1 < 0.05  # the cam holds the force flat over the working range
    bad = run_cli("static-force", "generic-highspeed-multibody", "--speed", "300", "--out", str(tmp_path / "b"),
                  cwd=tmp_path)
    assert bad.returncode == 2 and "--speed: '300' needs a unit" in bad.stderr and "Traceback" not in bad.stderr
    assert not (tmp_path / "b").exists()


def test_frf_frequency_options_refuse_bad_values(tmp_path, capsys):
    """pantocat frf --min-frequency/--max-frequency/--points: one message naming the option, exit 2,
    nothing written (the FRF itself over 0.5-40 Hz: docs/multibody-pantograph.md). The first case
    as a user meets it, in a process of its own; the others through the same entry point in this one."""
    from pantocat import cli

    cases = ((("--max-frequency", "40"), "--max-frequency: '40' needs a unit"),
             (("--min-frequency", "-1 Hz"), "--min-frequency: must be > 0 Hz"),
             (("--max-frequency", "0.2 Hz"), "--max-frequency: must be above --min-frequency (0.5 Hz)"),
             (("--max-frequency", "3 m"), "--max-frequency"),
             (("--points", "1"), "--points: needs at least 2 frequencies"))
    out = ["--out", str(tmp_path / "o")]
    r = run_cli("frf", "generic-highspeed-multibody", *cases[0][0], *out, cwd=tmp_path)
    assert r.returncode == 2 and cases[0][1] in r.stderr and "Traceback" not in r.stderr, r.stderr
    for args, message in cases[1:]:
        assert cli.main(["frf", "generic-highspeed-multibody", *args, *out]) == 2, args
        err = capsys.readouterr().err
        assert message in err and "Traceback" not in err, (args, err)
    assert not (tmp_path / "o").exists()


def test_bad_strip_bushing_refused_with_file_and_key(tmp_path):
    """A strip bushing without a positive stiffness, or its carrier mass without a unit: exit 2, the
    file and key named, nothing written."""
    base = yaml.safe_load((MODELS / "pantographs" / "generic-highspeed-multibody-bushings.yaml").read_text())
    for key, value, message in (("stiffness", "-5e4 N/m", "head.strips[rear].bushing.stiffness.value: must be > 0"),
                                ("carrier_mass", "0.4", "head.strips[rear].bushing.carrier_mass.value: '0.4' needs a unit")):
        d = yaml.safe_load(yaml.safe_dump(base))
        d["head"]["strips"][1]["bushing"][key]["value"] = value
        f = tmp_path / "bad-bushing.yaml"
        f.write_text(yaml.safe_dump(d))
        r = run_cli("frf", str(f), "--out", str(tmp_path / "o"), cwd=tmp_path)
        # the shipped file is a variant: its errors name the variant and its base, and list items by name
        where = "bad-bushing.yaml (a variant of generic-highspeed-multibody.yaml): "
        assert r.returncode == 2 and where + message in r.stderr, r.stderr
        assert "Traceback" not in r.stderr and not (tmp_path / "o").exists()
