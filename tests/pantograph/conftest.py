import os

import pytest


@pytest.fixture(scope="session", autouse=True)
def reduced_model_cache(tmp_path_factory):
    """Reduced flexible-body models are built once per test run: ``$PANTOCAT_CACHE`` when set, else
    one folder of this run, shared by its xdist workers (their temporary folders' parent)."""
    old = os.environ.get("PANTOCAT_CACHE")
    if old is None:
        base = tmp_path_factory.getbasetemp()
        run = base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base
        os.environ["PANTOCAT_CACHE"] = str(run / "reduced-cache")
    yield os.environ["PANTOCAT_CACHE"]
    if old is None:
        os.environ.pop("PANTOCAT_CACHE", None)
