"""3D runs: zero stagger reproduces the planar model, the contact follows the zig-zag, horns push
sideways, a wire off the bow is reported, and the 3D outputs are written."""
import json
from dataclasses import replace

import numpy as np
import pytest

from pantocat.config.catenary import LateralLayout
from pantocat.config.simulation import load_simulation
from pantocat.config.three_d import LateralInput
from pantocat.pantograph.head3d import OFF_BOW, ON_HORN, ON_STRIP
from pantocat.post.summary import summarize
from pantocat.solver.registry import simulate
from tests.conftest import STUDIES


def short(cfg, start: float, distance: float):
    pl = replace(cfg.pantographs[0], start=start)
    return replace(cfg, pantographs=(pl,), distance=distance, output=replace(cfg.output, solution_file=False),
                   analysis=replace(cfg.analysis, section=(start, start + distance)))


def en3d(start=10.0, distance=20.0, zero_stagger=False, lateral=None):
    cfg = short(load_simulation(STUDIES / "en50318-300kmh-3d.yaml"), start, distance)
    if zero_stagger:
        z = (0.0,) * len(cfg.catenary.support_x)
        cfg = replace(cfg, catenary=replace(cfg.catenary, lateral=LateralLayout(z, z, True)))
    if lateral is not None:
        cfg = replace(cfg, pantographs=(replace(cfg.pantographs[0], lateral=lateral),))
    return cfg


def test_zero_stagger_3d_run_is_the_planar_run():
    cfg = en3d(zero_stagger=True)
    r3, r2 = simulate(cfg), simulate(replace(cfg, dimensions=2))
    assert r3.time == pytest.approx(r2.time)
    assert np.max(np.abs(r3.strips[0].force - r2.strips[0].force)) < 1e-3  # N
    assert np.max(np.abs(r3.support_uplift - r2.support_uplift)) < 1e-6    # m
    assert np.max(np.abs(r3.strips[0].lateral)) < 1e-9
    assert np.all(r3.strips[0].zone == ON_STRIP)


@pytest.mark.extended
def test_friction_acts_along_the_track_as_in_the_planar_model():
    cfg = en3d(distance=10.0, zero_stagger=True)
    cfg = replace(cfg, contact=replace(cfg.contact, friction=0.3))
    r3, r2 = simulate(cfg), simulate(replace(cfg, dimensions=2))
    assert np.max(np.abs(r3.strips[0].force - r2.strips[0].force)) < 1e-3
    frictionless = simulate(replace(cfg, contact=replace(cfg.contact, friction=0.0)))
    assert np.max(np.abs(r3.strips[0].force - frictionless.strips[0].force)) > 1e-3  # it does something


def test_contact_position_follows_the_zig_zag_at_a_support():
    cfg = en3d(start=50.0, distance=20.0)  # passes the support at 60 m (stagger -0.2 m)
    r = simulate(cfg)
    s = r.strips[0]
    i = int(np.argmin(np.abs(r.positions["pantograph"] - 60.0)))
    assert abs(r.positions["pantograph"][i] - 60.0) < 0.1
    assert s.lateral[i] == pytest.approx(-0.2, abs=5e-3)
    # straight in plan view between supports: 0.4 m over 60 m
    j = int(np.argmin(np.abs(r.positions["pantograph"] - 54.0)))
    assert s.lateral[j] == pytest.approx(-0.2 + 0.4 * 6 / 60, abs=5e-3)


def test_wire_on_a_horn_gets_a_lateral_force_from_the_horn_normal():
    # wire at z ~ +0.13 m at x = 10 m; the centre line 0.6 m to the left puts it 0.73 m out, on the right horn
    cfg = en3d(distance=5.0, lateral=LateralInput(offset=-0.6))
    r = simulate(cfg)
    s = r.strips[0]
    assert np.all(s.zone == ON_HORN) and np.all(s.lateral > 0.55)
    horns = cfg.pantographs[0].model.horns
    slope = horns.drop / (horns.bow_width / 2 - 0.55)
    on = s.force > 1.0
    # normal (0, 1, -h')/|.|: lateral / vertical = -h' = slope, outwards (+z) on the wire
    assert s.lateral_force[on] / s.force[on] == pytest.approx(slope, rel=1e-6)
    assert np.mean(s.force[len(s.force) // 2:]) == pytest.approx(120.0, rel=0.15)
    lat = summarize(r)["pantographs"][0]["lateral"]
    assert lat["off_strip_pct"] == 100.0 and lat["on_horn_pct"] == 100.0 and "warning" not in lat


def test_wire_beyond_the_horns_leaves_the_bow_and_is_reported():
    cfg = en3d(distance=3.0, lateral=LateralInput(offset=-1.0))
    r = simulate(cfg)
    s = r.strips[0]
    assert np.all(s.zone == OFF_BOW) and np.all(s.force == 0.0)
    lat = summarize(r)["pantographs"][0]["lateral"]
    assert lat["off_bow_pct"] == 100.0
    assert "left the bow" in lat["warning"]


def test_3d_outputs(tmp_path):
    from pantocat.studies.run import run_to_folder

    cfg = en3d(distance=10.0, lateral=LateralInput(amplitude=0.05, frequency=2.0))
    summary = run_to_folder(replace(cfg, output=replace(cfg.output, solution_file=True)), tmp_path)
    for f in ("lateral.png", "strip_use.png", "summary.json", "timeseries.csv", "solution.sol"):
        assert (tmp_path / f).stat().st_size > 0
    header = (tmp_path / "timeseries.csv").read_text().splitlines()[0].split(",")
    assert "pantograph_head_lateral_m" in header
    d = json.loads((tmp_path / "summary.json").read_text())
    lat = d["pantographs"][0]["lateral"]
    for k in ("min_m", "max_m", "mean_m", "std_m", "off_strip_pct", "strip_use"):
        assert k in lat
    use = lat["strip_use"]["head"]
    # every recorded step in the section in contact lands in one bin
    assert sum(use["contact_time_s"]) == pytest.approx(10.0 / cfg.speed, rel=0.05)
    assert sum(use["force_sliding_distance_Nm"]) == pytest.approx(120.0 * 10.0, rel=0.1)  # F·V·t ≈ F·distance
    assert lat["max_m"] - lat["min_m"] > 0.05  # the sway moves the contact point
    assert d["dimensions"] == 3 and summary["pantographs"][0]["lateral"]
    # the viewer rebuilds the 3D system: the frames fit it, and the head carries strip and horns
    from pantocat.studies.view import load_for_viewer

    _, mbs, solution = load_for_viewer(cfg, tmp_path / "solution.sol")
    assert int(solution["columnsExported"][0]) == mbs.systemData.ODE2Size()
    shown = [mbs.GetObject(i) for i in range(mbs.systemData.NumberOfObjects())
             if mbs.GetObject(i)["objectType"] == "Mass1D" and mbs.GetObject(i)["Vshow"]]
    assert len(shown) == 1  # the head
    i = next(i for i in range(mbs.systemData.NumberOfObjects()) if mbs.GetObject(i) is not None
             and mbs.GetObject(i)["objectType"] == "Mass1D" and mbs.GetObject(i)["Vshow"])
    kinds = {g["type"] for g in mbs.GetObject(i, addGraphicsData=True)["VgraphicsData"]}
    assert kinds == {"TriangleList", "Lines"}  # the strip and the horns


@pytest.fixture(scope="module")
def planar_en():
    cfg = load_simulation(STUDIES / "en50318-300kmh.yaml")
    return summarize(simulate(replace(cfg, output=replace(cfg.output, solution_file=False))))


def full_3d(zero_stagger: bool = False):
    cfg = load_simulation(STUDIES / "en50318-300kmh-3d.yaml")
    cfg = replace(cfg, output=replace(cfg.output, solution_file=False))
    if zero_stagger:
        z = (0.0,) * len(cfg.catenary.support_x)
        cfg = replace(cfg, catenary=replace(cfg.catenary, lateral=LateralLayout(z, z, True)))
    return cfg, simulate(cfg)


@pytest.mark.extended  # two full EN runs (3D and planar): the long-study tier
def test_en50318_300kmh_3d_with_zero_stagger_matches_the_planar_model(planar_en):
    _, r = full_3d(zero_stagger=True)
    s = summarize(r)
    a, b = s["pantographs"][0]["stats"], planar_en["pantographs"][0]["stats"]
    print(f"mean {a['mean_N']:.4f} / {b['mean_N']:.4f} N, sigma {a['std_N']:.4f} / {b['std_N']:.4f} N, "
          f"uplift {s['uplift_max_mm']:.4f} / {planar_en['uplift_max_mm']:.4f} mm")
    assert a["mean_N"] == pytest.approx(b["mean_N"], rel=0.005)
    assert a["std_N"] == pytest.approx(b["std_N"], rel=0.01)
    assert s["uplift_max_mm"] == pytest.approx(planar_en["uplift_max_mm"], abs=1.0)


@pytest.mark.extended
def test_en50318_300kmh_3d_with_stagger_keeps_sigma_and_follows_the_zig_zag(planar_en):
    from pantocat.studies.validation import check, load_validation

    cfg, r = full_3d()
    s = summarize(r)
    a, b = s["pantographs"][0]["stats"], planar_en["pantographs"][0]["stats"]
    print(f"sigma 3D {a['std_N']:.3f} N, planar {b['std_N']:.3f} N")
    assert a["std_N"] == pytest.approx(b["std_N"], rel=0.02)
    # the lateral contact position at every support passed: within 5 mm of the stagger
    x = r.positions["pantograph"]
    passed = [(xs, z) for xs, z in zip(cfg.catenary.support_x, cfg.catenary.lateral.contact_wire) if x[0] <= xs <= x[-1]]
    assert len(passed) >= 5
    for xs, z in passed:
        i = int(np.argmin(np.abs(x - xs)))
        assert r.strips[0].lateral[i] == pytest.approx(z, abs=5e-3), xs
    lat = s["pantographs"][0]["lateral"]
    assert lat["off_strip_pct"] == 0.0 and lat["max_m"] == pytest.approx(0.2, abs=5e-3)
    # the EN 50318 table of the 3D run passes and misses where the planar run does
    # (docs/validation.md: at 300 km/h only the actual minimum misses)
    ranges = next(c.ranges for c in load_validation(STUDIES / "validation-en50318.yaml").cases
                  if c.simulation.speed == cfg.speed)
    assert [q["pass"] for q in check(s, ranges)] == [q["pass"] for q in check(planar_en, ranges)]


@pytest.mark.extended
def test_run_command_in_3d_reports_the_lateral_position(tmp_path):
    import yaml

    from tests.conftest import run_cli

    d = yaml.safe_load((STUDIES / "en50318-300kmh-3d.yaml").read_text())
    for k in ("catenary",):
        d[k] = str((STUDIES / d[k]).resolve())
    d["pantographs"][0]["model"] = str((STUDIES / d["pantographs"][0]["model"]).resolve())
    d.update(distance="5 m", analysis={"section": ["10 m", "15 m"]}, outputs={"solution_file": False})
    f = tmp_path / "sim.yaml"
    f.write_text(yaml.safe_dump(d))
    r = run_cli("run", str(f), "--out", str(tmp_path / "o"), cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "lateral contact position" in r.stdout and "lateral.png, strip_use.png" in r.stdout
