"""The run's figures drawn in a forked second process (post/figure_process.py) are the figures
drawn in-process, byte for byte, and a failed process falls back to drawing them here."""
import base64

import pytest

from pantocat.post.figure_process import FigureProcess, figure_names
from pantocat.studies.run import write_result_folder

from .pictures import short_run


@pytest.fixture(scope="module")
def inline(tmp_path_factory):
    out = tmp_path_factory.mktemp("inline")
    return out, short_run("en50318-300kmh-fast", out, distance=20.0)


def _pngs(folder):
    return {p.name: p.read_bytes() for p in sorted(folder.glob("*.png"))}


def test_figures_from_the_second_processes_equal_those_drawn_in_process(inline, tmp_path):
    folder, result = inline
    with FigureProcess() as figures:
        write_result_folder(result, tmp_path, figures=figures)
    assert sorted(_pngs(tmp_path)) == sorted(figure_names(result)) == ["contact_force.png", "uplift.png"]
    assert _pngs(tmp_path) == _pngs(folder)
    page = (tmp_path / "report.html").read_text()
    assert all(base64.b64encode(png).decode() in page for png in _pngs(tmp_path).values())  # written after them
    assert (tmp_path / "summary.json").is_file()


def test_a_dead_figure_process_means_the_figures_are_drawn_here(inline, tmp_path):
    folder, result = inline
    with FigureProcess() as figures:
        for proc, _ in figures._procs:
            proc.kill()
            proc.join()
        write_result_folder(result, tmp_path, figures=figures)
    assert _pngs(tmp_path) == _pngs(folder)


def test_an_unused_figure_process_is_stopped():
    figures = FigureProcess()
    procs = [p for p, _ in figures._procs]
    assert procs and all(p.is_alive() for p in procs)
    figures.close()
    assert not any(p.is_alive() for p in procs)


def test_two_figure_processes_share_the_figures(inline, tmp_path):
    folder, result = inline
    with FigureProcess(count=2) as figures:
        write_result_folder(result, tmp_path, figures=figures)
    assert _pngs(tmp_path) == _pngs(folder)
