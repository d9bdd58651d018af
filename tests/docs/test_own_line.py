"""docs/own-line.md: every command on the page runs, from a folder holding docs/, and exits as the
page says (0, or 2 where a comment says so); what the page shows of their output is what they print."""
from __future__ import annotations

import re
import shlex
import subprocess
import sys

import pytest
from tests.conftest import ROOT

PAGE = ROOT / "docs" / "own-line.md"


def commands() -> list[tuple[list[str], int]]:
    """The page's ``$`` lines in console blocks, with the exit code each is said to give."""
    out = []
    for block in re.findall(r"```console\n(.*?)```", PAGE.read_text(), flags=re.S):
        for line in block.splitlines():
            if line.startswith("$ "):
                text, _, comment = line[2:].partition("#")
                code = re.search(r"exit (\d)", comment)
                out.append((shlex.split(text), int(code.group(1)) if code else 0))
    return out


def shown_lines() -> list[str]:
    """The lines the page shows in text blocks (output), '...' aside."""
    return [line.strip() for block in re.findall(r"```text\n(.*?)```", PAGE.read_text(), flags=re.S)
            for line in block.splitlines() if line.strip() and line.strip() != "..."]


@pytest.mark.extended
def test_every_command_of_the_page_runs_and_prints_what_it_shows(tmp_path):
    (tmp_path / "docs").symlink_to(ROOT / "docs")
    env = {"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin", "MPLBACKEND": "Agg", "EXUDYN_SUPPRESS_UI_WINDOW_OPEN": "1",
           "PANTOCAT_CACHE": str(tmp_path / ".cache")}
    printed = ""
    cmds = commands()
    assert [c[0][:2] for c in cmds][:2] == [["pantocat", "new"], ["pantocat", "check"]]
    assert any(c[0][:2] == ["pantocat", "run"] for c in cmds) and any("en50367_assessment.py" in c[0][1] for c in cmds
                                                                      if len(c[0]) > 1)
    for argv, code in cmds:
        run = [sys.executable, "-m", "pantocat", *argv[1:]] if argv[0] == "pantocat" else [sys.executable, *argv[1:]]
        done = subprocess.run(run, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=900)
        assert done.returncode == code, (argv, done.stdout[-2000:], done.stderr[-2000:])
        assert "Traceback" not in done.stderr, done.stderr
        printed += done.stdout
    missing = [line for line in shown_lines() if line not in printed]
    assert not missing, missing
