import os
import tempfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
MODELS = ROOT / "models"
STUDIES = ROOT / "studies"

os.environ.setdefault("EXUDYN_SUPPRESS_UI_WINDOW_OPEN", "1")
# cached static states of this test session stay out of the user's ~/.cache/pantocat
os.environ.setdefault("PANTOCAT_CACHE", tempfile.mkdtemp(prefix="pantocat-test-cache-"))


@pytest.fixture(autouse=True)
def _run_in_tmp(tmp_path, monkeypatch):
    """Exudyn may write a solution/ folder into the working directory: keep it out of the repo."""
    monkeypatch.chdir(tmp_path)


def write_yaml(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path
