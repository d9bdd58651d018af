"""`pantocat render` and `pantocat export` from the command line: bad input gives one message
naming what and the allowed values, exit code 2, and writes nothing."""
import pytest

from pantocat.cli import main

from ..post.pictures import short_run


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    short_run("en50318-300kmh-fast", out, distance=10.0)
    return out


def one_error(capsys) -> str:
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.startswith("pantocat: error:")]
    assert len(lines) == 1, err
    return lines[0]


@pytest.mark.parametrize("argv, words", [
    (["render", "{run}", "--pantograph", "rear"], ["'rear'", "allowed: pantograph"]),
    (["render", "{run}", "--animation", "avi"], ["'avi'", "mp4, gif, none"]),
    (["render", "{run}", "--every", "0"], ["--every", "at least 1"]),
    (["export", "{run}", "--format", "obj"], ["'obj'", "allowed: vtk"]),
    (["render", "{empty}"], ["no summary.json"]),
    (["export", "{empty}"], ["no summary.json"]),
])
def test_bad_input_is_one_message_and_exit_code_2_and_nothing_written(run, tmp_path, capsys, argv, words):
    empty = tmp_path / "empty"
    empty.mkdir()
    out = tmp_path / "pictures"
    argv = [a.format(run=run, empty=empty) for a in argv] + ["--out", str(out)]
    assert main(argv) == 2
    message = one_error(capsys)
    for w in words:
        assert w in message
    assert not out.exists()


def test_a_run_without_the_solution_file_says_so(run, tmp_path, capsys):
    import shutil

    bare = tmp_path / "bare"
    shutil.copytree(run, bare)
    (bare / "geometry.json").unlink()
    assert main(["render", str(bare), "--out", str(tmp_path / "p")]) == 2
    assert "solution_file" in one_error(capsys)
    assert not (tmp_path / "p").exists()


def test_render_and_export_write_their_files(run, tmp_path, capsys):
    assert main(["render", str(run), "--every", "5", "--out", str(tmp_path / "r")]) == 0
    assert {p.name for p in (tmp_path / "r").iterdir()} == {"animation.mp4", "still_max_force.png", "render.json"}
    assert main(["export", str(run), "--out", str(tmp_path / "v")]) == 0
    files = {p.suffix for p in (tmp_path / "v").iterdir()}
    assert files == {".pvd", ".vtu"}  # no temporary folder left behind
