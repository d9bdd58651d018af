"""What every test module shares: the repository's folders, a test-run cache folder, and the
helpers test modules use (here, not imported from one another)."""
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
MODELS = ROOT / "models"
STUDIES = ROOT / "studies"

os.environ.setdefault("EXUDYN_SUPPRESS_UI_WINDOW_OPEN", "1")
_OWN_CACHE: list[str] = []


def pytest_configure(config):
    """One cache folder per test run (static states, reduced flexible bodies, parsed quantities),
    out of the user's ~/.cache/pantocat unless ``$PANTOCAT_CACHE`` names one: set here, in the
    process that starts the xdist workers before they start, so they and the CLI processes of the
    tests (:func:`run_cli`) share it and each expensive state is built once per run."""
    if "PANTOCAT_CACHE" not in os.environ:
        _OWN_CACHE.append(tempfile.mkdtemp(prefix="pantocat-test-cache-"))
        os.environ["PANTOCAT_CACHE"] = _OWN_CACHE[0]


def pytest_unconfigure(config):
    for folder in _OWN_CACHE:  # only the folder this process made (a worker made none)
        shutil.rmtree(folder, ignore_errors=True)


# the folders holding the long runs, first: xdist hands whole modules to the two workers in this
# order, so the short modules (cli, docs, catenary, ...) fill the tail instead of one long study
# module running alone on one worker while the other idles
LONG_FIRST = ("tests/studies/", "tests/solver/", "tests/pantograph/")


def pytest_collection_modifyitems(config, items):
    if config.option.markexpr != "extended":   # the README's tier keeps its measured order
        return

    def rank(item) -> int:
        return next((i for i, folder in enumerate(LONG_FIRST) if item.nodeid.startswith(folder)), len(LONG_FIRST))

    items.sort(key=rank)  # stable: a module's tests keep their order


@pytest.fixture(autouse=True)
def _run_in_tmp(tmp_path, monkeypatch):
    """Exudyn may write a solution/ folder into the working directory: keep it out of the repo."""
    monkeypatch.chdir(tmp_path)


def write_yaml(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


def run_cli(*args, cwd):
    """``python -m pantocat ARGS`` in a fresh process with this checkout first on the path."""
    env = {"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin", "EXUDYN_SUPPRESS_UI_WINDOW_OPEN": "1",
           "PANTOCAT_CACHE": os.environ.get("PANTOCAT_CACHE", "off")}
    return subprocess.run([sys.executable, "-m", "pantocat", *args], cwd=cwd, capture_output=True, text=True,
                          env=env, timeout=120)


PNEUMATIC = MODELS / "pantographs" / "benchmark-3mass-two-strips-pneumatic.yaml"


def tiny_simulation(tmp_path, model=PNEUMATIC):
    """An 8 m run on the tram trolley line at 60 km/h (the cheapest simulation file there is)."""
    sim = {"name": "tiny", "catenary": str(MODELS / "catenaries" / "tram-trolley-30m.yaml"),
           "pantographs": [{"name": "p", "model": str(model), "start": "40 m"}], "speed": "60 km/h",
           "distance": "8 m", "analysis": {"section": ["41 m", "47 m"]}, "outputs": {"solution_file": False}}
    (tmp_path / "sim.yaml").write_text(yaml.safe_dump(sim))
    return tmp_path / "sim.yaml"
