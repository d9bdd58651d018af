"""report.html: one self-contained page per run and per study (checked for structure here; the
page was also looked at in headless Chromium without network, docs/pictures.md)."""
import json
import re
import shutil

import pytest

from pantocat.post.report import write_study_report

from .pictures import short_run


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    short_run("en50318-300kmh-fast", out, distance=20.0)
    return out


def assert_self_contained(page: str) -> None:
    assert page.startswith("<!DOCTYPE html>")
    assert not re.search(r"https?://", page), "a network reference"
    assert "<script" not in page and "<link" not in page and "@import" not in page
    sources = re.findall(r'src="([^"]*)"', page)
    assert sources and all(s.startswith("data:image/png;base64,") for s in sources)


def test_every_run_writes_a_self_contained_report_with_its_statistics(run):
    page = (run / "report.html").read_text(encoding="utf-8")
    assert_self_contained(page)
    summary = json.loads((run / "summary.json").read_text())
    stats = summary["pantographs"][0]["stats"]
    for q in ("mean_N", "std_N", "stat_max_N", "stat_min_N", "max_N", "min_N"):
        assert f">{stats[q]:.1f}<" in page, q
    assert page.count("data:image/png;base64,") == 2  # contact force and uplift
    assert f"pantocat run {summary['file']}" in page
    assert "&quot;contact_wire&quot;" in page  # the resolved configuration


def test_a_study_page_shows_every_case_and_links_its_report(run, tmp_path):
    for name in ("250kmh", "300kmh"):
        shutil.copytree(run, tmp_path / name)
    (tmp_path / "sweep.json").write_text(json.dumps({"sweep": "speed sweep", "simulation": "x.yaml", "cases": []}))
    page = write_study_report(tmp_path, "sweep", "pantocat sweep x.yaml --out out").read_text(encoding="utf-8")
    assert_self_contained(page)
    assert 'href="250kmh/report.html"' in page and 'href="300kmh/report.html"' in page
    assert page.count("data:image/png;base64,") == 2  # one figure per case
    assert "pantocat sweep x.yaml --out out" in page
