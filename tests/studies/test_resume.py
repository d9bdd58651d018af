"""An interrupted validation study resumes: finished cases are neither lost nor run again."""
import pytest
import yaml

import pantocat.studies.run as run_module
from pantocat.studies.validation import load_validation, run_validation
from tests.conftest import MODELS


def tiny_study(tmp_path):
    sim = {"name": "tiny", "catenary": str(MODELS / "catenaries" / "tram-trolley-30m.yaml"),
           "pantographs": [{"name": "p", "model": str(MODELS / "pantographs" / "en50318-2mass.yaml"), "start": "40 m"}],
           "distance": "6 m", "analysis": {"section": ["41 m", "45 m"]}, "outputs": {"solution_file": False}}
    for v in (40, 60):
        (tmp_path / f"sim{v}.yaml").write_text(yaml.safe_dump({**sim, "speed": f"{v} km/h"}))
    study = {"name": "tiny", "provenance": "assumed",
             "cases": [{"simulation": f"sim{v}.yaml", "ranges": {"mean_N": [0, 1000]}} for v in (40, 60)]}
    (tmp_path / "study.yaml").write_text(yaml.safe_dump(study))
    return load_validation(tmp_path / "study.yaml")


def test_interrupted_study_resumes_without_repeating_finished_cases(tmp_path, monkeypatch):
    study = tiny_study(tmp_path)
    out = tmp_path / "out"
    first = run_validation(study, out)
    assert first["all_pass"]
    # interrupt: the second case never finished (no summary.json)
    (out / "60kmh" / "summary.json").unlink()
    calls = []
    real = run_module.simulate
    monkeypatch.setattr(run_module, "simulate", lambda cfg, *a, **k: calls.append(cfg.speed) or real(cfg, *a, **k))
    second = run_validation(study, out)
    assert len(calls) == 1 and abs(calls[0] * 3.6 - 60) < 1e-9
    assert second["cases"][0] == first["cases"][0]
    # a changed configuration is not mistaken for a finished one
    (tmp_path / "sim40.yaml").write_text((tmp_path / "sim40.yaml").read_text().replace("6 m", "7 m"))
    changed = load_validation(tmp_path / "study.yaml")
    calls.clear()
    run_validation(changed, out)
    assert len(calls) == 1 and abs(calls[0] * 3.6 - 40) < 1e-9


@pytest.mark.extended
def test_validation_on_the_dask_engine_gives_the_in_process_results(tmp_path):
    from pantocat.studies.engine import Engine

    study = tiny_study(tmp_path)
    serial = run_validation(study, tmp_path / "serial")
    with Engine(n_workers=2) as engine:
        on_dask = run_validation(study, tmp_path / "dask", engine=engine)
    for a, b in zip(serial["cases"], on_dask["cases"]):
        assert [q["value"] for q in a["quantities"]] == [q["value"] for q in b["quantities"]]
    assert (tmp_path / "dask" / "60kmh" / "summary.json").exists()
