"""``pantocat locate``: the record reader, the size and position fit of a candidate's force change,
the search range, and the recognition of a defect from a record made by a run (extended tier)."""

import numpy as np
import pytest
import yaml

from pantocat.config.catenary import load_catenary
from pantocat.errors import ConfigError
from pantocat.studies import locate as L
from tests.cli.test_cli_errors import run_cli
from tests.conftest import MODELS

EN = MODELS / "catenaries" / "en50318-2002.yaml"
PANTOGRAPH = MODELS / "pantographs" / "en50318-2mass.yaml"


def test_record_read_from_position_force_and_from_a_run_timeseries(tmp_path):
    (tmp_path / "a.csv").write_text("position,force\n" + "".join(f"{x},{100 + x}\n" for x in range(12)))
    x, f = L.read_record(tmp_path / "a.csv")
    assert x[3] == 3.0 and f[3] == 103.0
    # a run's timeseries.csv: the raw force, not the filtered column beside it
    (tmp_path / "t.csv").write_text("time_s,position_m,pantograph_position_m,pantograph_force_N,"
                                    "pantograph_force_filtered_N\n" + "".join(f"{x},{x},{x},{x + 1},{-x}\n" for x in range(12)))
    x, f = L.read_record(tmp_path / "t.csv")
    assert f[5] == 6.0


BAD_RECORDS = {
    "missing": ("position,forces\n0,1\n1,2\n", "r.csv: force: CSV line 1: missing column force or force_N"),
    "no position": ("where,force\n0,1\n1,2\n", "r.csv: position: CSV line 1: missing column position or position_m"),
    "not monotonic": ("position,force\n0,100\n2,100\n1,100\n" + "".join(f"{x},100\n" for x in range(3, 20)),
                      "r.csv: position: CSV line 4: positions must increase, 1 m after 2 m"),
    "not a number": ("position,force\n0,100\n1,much\n", "r.csv: force: CSV line 3: expected a number"),
}


@pytest.mark.parametrize("case", list(BAD_RECORDS))
def test_bad_record_named_with_file_key_and_csv_line(tmp_path, case):
    text, message = BAD_RECORDS[case]
    (tmp_path / "r.csv").write_text(text)
    with pytest.raises(ConfigError) as exc:
        L.read_record(tmp_path / "r.csv")
    assert message in str(exc.value)


@pytest.mark.parametrize("case", ["missing", "not monotonic"])
def test_bad_record_exits_2_with_file_key_and_csv_line(tmp_path, case):
    text, message = BAD_RECORDS[case]
    (tmp_path / "r.csv").write_text(text)
    r = run_cli("locate", "r.csv", "--line", str(EN), "--pantograph", str(PANTOGRAPH), "--speed", "300 km/h",
                "--out", str(tmp_path / "o"), cwd=tmp_path)
    assert r.returncode == 2
    assert message in r.stderr, r.stderr
    assert "Traceback" not in r.stderr
    assert not (tmp_path / "o").exists()


def _bump(grid, x0, width=2.0):
    return np.exp(-((grid - x0) / width) ** 2) * np.sin(2 * np.pi * (grid - x0) / 4.0)


def test_size_and_position_fitted_from_the_reference_change():
    grid = np.arange(250.0, 350.0, L.GRID_STEP_M)
    cand = L.Candidate("point_mass", L.Slot("mid", 300.0), L.SIZES["point_mass"].reference)
    signature = 10.0 * _bump(grid, 300.0)          # the change at the reference 5 kg
    residual = 1.4 * 10.0 * _bump(grid, 300.8)     # 7 kg, 0.8 m further on
    fit, m = L.fitted(cand, signature, residual)
    assert fit.size == pytest.approx(7.0, rel=1e-3)
    assert fit.slot.x == pytest.approx(300.8, abs=1e-9)
    assert m < 1e-6
    # a size outside the range is held at its bound (10 kg), and a dropper's candidate is not moved
    assert L.fitted(cand, signature, 5.0 * signature)[0].size == pytest.approx(10.0)
    drop = L.Candidate("dropper_length", L.Slot("dropper", 300.0, span=5, dropper=9), -0.02)
    fit, _ = L.fitted(drop, signature, 0.5 * np.roll(signature, 8))
    assert fit.slot.x == 300.0 and -0.02 < fit.size < 0.0
    missing = L.Candidate("dropper_missing", L.Slot("dropper", 300.0, span=5, dropper=9), 0.0)
    assert L.fitted(missing, signature, signature) == (missing, 0.0)


def test_search_range_covers_the_defect_and_not_the_whole_window():
    model = load_catenary(EN)
    grid = np.arange(240.0, 360.0, L.GRID_STEP_M)
    rng = np.random.default_rng(0)
    residual = 30.0 * _bump(grid, 303.0, 3.0) + rng.normal(0.0, 1.0, grid.size)
    lo, hi = L.where(grid, residual, model)
    assert lo < 300.0 and hi > 303.0
    assert hi - lo <= 8 * 6.5 + 1e-9


def test_drawn_defects_lie_in_the_range_with_sizes_in_the_shipped_ranges():
    model = load_catenary(EN)
    rng = np.random.default_rng(3)
    for _ in range(40):
        d = L.draw_defect(model, rng, 250.0, 350.0)
        assert 250.0 - 7.5 <= L.defect_position(model, d) <= 350.0 + 7.5
        r = L.SIZES[d.type]
        size = {"dropper_length": abs(d.error), "steady_arm": abs(d.error), "point_mass": d.mass,
                "height_step": abs(d.angle), "wear": 1.0 - d.remaining_section}.get(d.type)
        if size is not None:
            assert r.low <= size <= r.high


def _short_line(tmp_path):
    """The EN 50318 line cut to three spans: the search over its central span."""
    d = yaml.safe_load(EN.read_text())
    d["spans"]["count"] = 3
    path = tmp_path / "en-3-spans.yaml"
    path.write_text(yaml.safe_dump(d))
    return path


@pytest.mark.extended
@pytest.mark.parametrize("seed", [11, 12])
def test_a_defect_is_recognised_from_a_noisy_record(tmp_path, seed):
    """A record made by a run with one drawn defect (5 % noise, speed off by up to 2 %) is searched
    on the healthy line: its position within one dropper interval and its type found."""
    base = L.base_simulation(_short_line(tmp_path), PANTOGRAPH, "300 km/h")
    lo, hi = base.section()
    rng = np.random.default_rng(seed)
    defect = L.draw_defect(base.catenary, rng, lo + 10.0, hi - 10.0)
    speed = base.speed * (1.0 + rng.uniform(-0.02, 0.02))
    record = L.make_record(base, defect, speed, 0.05, rng, tmp_path / "record.csv")
    result = L.locate(record, base, tmp_path / "search")
    x = L.defect_position(base.catenary, defect)
    best = result["best"]
    assert abs(best["position_m"] - x) <= L.dropper_interval(base.catenary, x), (defect, best)
    slack = defect.type == "dropper_length" and defect.error > 0
    assert best["type"] == ("dropper_missing" if slack else defect.type), (defect, best)
    assert (tmp_path / "search" / "locate.json").is_file()


@pytest.mark.extended
def test_the_shipped_example_record_is_recognised(tmp_path):
    """studies/locate/en50318-300kmh-record.csv was made by
    ``python benchmarks/locate_recognition.py --example ... --seed 11``: a dropper (span 6,
    dropper 2, x = 310.5 m) cut 25 mm short, at 295.8 km/h, 5 % noise. The search is told 300 km/h."""
    from pantocat.cli import main
    from tests.conftest import ROOT

    record = ROOT / "studies" / "locate" / "en50318-300kmh-record.csv"
    # in this process: the CLI helper's 120 s limit is less than the 45 runs take on a loaded machine
    assert main(["locate", str(record), "--line", "en50318-2002", "--pantograph", "en50318-2mass",
                 "--speed", "300 km/h", "--workers", "2", "--out", str(tmp_path / "o")]) == 0
    best = yaml.safe_load((tmp_path / "o" / "locate.json").read_text())["best"]
    assert best["type"] == "dropper_length"
    assert abs(best["position_m"] - 310.5) <= best["dropper_interval_m"]
    assert (tmp_path / "o" / "locate.png").is_file()
