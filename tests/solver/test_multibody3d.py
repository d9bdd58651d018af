"""The multibody pantograph in 3D (pantograph/bodies3d.py): the same linkage of 3D rigid bodies
against the planar one it generalises (statics, a run with zero stagger), its strips following the
zig-zag, and the viewer's 3D drawing."""
from dataclasses import replace

import exudyn as exu
import numpy as np
import pytest

from pantocat.config.catenary import LateralLayout
from pantocat.config.pantograph import load_pantograph
from pantocat.config.simulation import load_simulation
from pantocat.pantograph import build_pantograph
from pantocat.pantograph.head3d import ON_STRIP
from pantocat.pantograph.multibody import tree_joints
from pantocat.solver.registry import simulate
from tests.conftest import MODELS, STUDIES

MB = MODELS / "pantographs" / "generic-highspeed-multibody.yaml"
PNEUMATIC = MODELS / "pantographs" / "generic-highspeed-multibody-pneumatic.yaml"


def mb3d(start=10.0, distance=10.0, zero_stagger=False, **solver):
    cfg = load_simulation(STUDIES / "en50318-300kmh-multibody-3d.yaml")
    cfg = replace(cfg, pantographs=(replace(cfg.pantographs[0], start=start),), distance=distance,
                  output=replace(cfg.output, solution_file=False), analysis=replace(cfg.analysis, section=(start, start + distance)),
                  solver=replace(cfg.solver, **solver))
    if zero_stagger:
        z = (0.0,) * len(cfg.catenary.support_x)
        cfg = replace(cfg, catenary=replace(cfg.catenary, lateral=LateralLayout(z, z, True)))
    return cfg


def built(path, dimensions):
    mbs = exu.SystemContainer().AddSystem()
    return mbs, build_pantograph(mbs, load_pantograph(path), name="p", x0=0.0, speed=300 / 3.6, head_height=5.3,
                                 keep=[], dimensions=dimensions)


def test_spanning_tree_holds_every_body_once():
    model = load_pantograph(MB)
    tree = tree_joints(model)
    # one tree edge per moving body; the pins closing loops act in the plane only
    assert len(tree) == len(model.bodies)
    assert tree == {"lower_arm_pivot", "tie_rod_base", "knee", "bow_pivot", "upper_rod_lower"}


@pytest.mark.parametrize("path", [MB, PNEUMATIC], ids=["spring box", "pneumatic"])
def test_static_state_of_the_3d_linkage_is_the_planar_one(path):
    """Same linkage, same static equilibrium: strip forces and every in-plane coordinate."""
    mbs2, h2 = built(path, 2)
    mbs3, h3 = built(path, 3)
    assert h3.static_strip_forces == pytest.approx(h2.static_strip_forces, rel=1e-9)
    q2 = [np.asarray(mbs2.GetNodeParameter(n, "initialCoordinates")) for n in h2.built.nodes]
    q3 = [np.asarray(mbs3.GetNodeParameter(n, "initialCoordinates")) for n in h3.built.nodes]
    assert len(q2) == len(q3)
    for a, b in zip(q2, q3):
        assert b[[0, 1, 5]] == pytest.approx(a, abs=1e-9)   # x, y, rotation about z
        assert b[[2, 3, 4]] == pytest.approx(0.0, abs=1e-12)  # held in the plane
    assert [s.reference_y for s in h3.strips] == pytest.approx([s.reference_y for s in h2.strips])


def test_zero_stagger_run_is_the_planar_multibody_run():
    """A rigid 3D linkage confined to its plane: the planar run to the Newton tolerance (1e-7 here;
    at the default 1e-5 the two differ by ~1e-5 N over 10 m, ~0.03 N over 20 m)."""
    cfg = mb3d(zero_stagger=True, newton_tolerance=1e-7)
    r3, r2 = simulate(cfg), simulate(replace(cfg, dimensions=2))
    assert r3.time == pytest.approx(r2.time)
    for s3, s2 in zip(r3.strips, r2.strips):
        assert np.max(np.abs(s3.force - s2.force)) < 1e-6     # N, of ~70 N
        assert np.max(np.abs(s3.height - s2.height)) < 1e-9   # m
        assert np.max(np.abs(s3.lateral)) < 1e-12 and np.all(s3.zone == ON_STRIP)
    assert np.max(np.abs(r3.support_uplift - r2.support_uplift)) < 1e-9


def test_both_strips_follow_the_zig_zag_at_a_support():
    cfg = mb3d(start=50.0, distance=15.0)  # the front strip passes the support at 60 m (stagger -0.2 m)
    r = simulate(cfg)
    x = r.positions["multibody"]
    for s in r.strips:
        i = int(np.argmin(np.abs(x + s.x_offset - 60.0)))
        assert s.lateral[i] == pytest.approx(-0.2, abs=5e-3), s.strip
        assert np.all(s.zone == ON_STRIP)
    # in plan view the wire runs straight between supports: each strip sees it where it crosses
    zig = cfg.catenary.lateral.contact_wire
    for s in r.strips:
        expected = np.interp(x + s.x_offset, cfg.catenary.support_x, zig)
        assert np.max(np.abs(s.lateral - expected)) < 5e-3, s.strip


def test_viewer_draws_strips_of_their_length_and_the_horns():
    mbs, h = built(MB, 3)
    strip = mbs.GetObject(h.built.bodies["bow"], addGraphicsData=True)
    assert {g["type"] for g in strip["VgraphicsData"]} == {"Lines"}   # bow frame and both horns
    node_types = {mbs.GetNode(n)["nodeType"] for n in h.built.nodes}
    assert node_types == {"RigidBodyRxyz"}
    objs = [mbs.GetObject(i, addGraphicsData=True) for i in range(mbs.systemData.NumberOfObjects())]
    bricks = [o for o in objs if o["objectType"] == "RigidBody" and o["VgraphicsData"]
              and o["VgraphicsData"][0]["type"] == "TriangleList"]
    assert len(bricks) == 2   # the two strips, drawn across the track
    z = np.asarray(bricks[0]["VgraphicsData"][0]["points"]).reshape(-1, 3)[:, 2]
    assert np.ptp(z) == pytest.approx(1.2)
    # the frame across the track: the lower arm drawn as two tubes 0.6 m apart (file: width)
    arm = mbs.GetObject(h.built.bodies["lower_arm"], addGraphicsData=True)["VgraphicsData"]
    z_arm = np.concatenate([np.asarray(g["points"]).reshape(-1, 3)[:, 2] for g in arm])
    assert np.ptp(z_arm) == pytest.approx(0.6)


def test_lateral_offset_moves_the_contact_point_on_both_strips():
    from pantocat.config.three_d import LateralInput

    cfg = mb3d(distance=3.0, zero_stagger=True)
    r0 = simulate(cfg)
    r1 = simulate(replace(cfg, pantographs=(replace(cfg.pantographs[0], lateral=LateralInput(offset=0.1)),)))
    for a, b in zip(r0.strips, r1.strips):
        assert b.lateral - a.lateral == pytest.approx(-0.1, abs=1e-9)   # the wire runs 0.1 m left of centre
        assert b.force == pytest.approx(a.force, abs=1e-9)              # flat strip: the same vertical contact


@pytest.mark.extended
def test_run_folder_and_viewer_of_a_3d_multibody_run(tmp_path):
    import json

    from pantocat.studies.run import run_to_folder
    from pantocat.studies.view import load_for_viewer

    cfg = mb3d(distance=3.0)
    run_to_folder(replace(cfg, output=replace(cfg.output, solution_file=True)), tmp_path)
    header = (tmp_path / "timeseries.csv").read_text().splitlines()[0].split(",")
    assert {"multibody_front_lateral_m", "multibody_rear_lateral_m"} <= set(header)
    # pictures find the linkage's 3D nodes (geometry.json) and the viewer rebuilds the same system
    geometry = json.loads((tmp_path / "geometry.json").read_text())
    kinds = {n["kind"] for n in geometry["pantographs"][0]["nodes"]}
    assert kinds == {"rigid3d"} and geometry["dimension"] == 3
    _, mbs, solution = load_for_viewer(cfg, tmp_path / "solution.sol")
    assert int(solution["columnsExported"][0]) == mbs.systemData.ODE2Size()


# -- the full EN 50318 line at 300 km/h (extended tier: three full runs) ----------------------
def full(dimensions: int, zero_stagger: bool = False):
    from pantocat.post.summary import summarize

    name = "en50318-300kmh-multibody-3d.yaml" if dimensions == 3 else "en50318-300kmh-multibody.yaml"
    cfg = load_simulation(STUDIES / name)
    cfg = replace(cfg, output=replace(cfg.output, solution_file=False))
    if zero_stagger:
        z = (0.0,) * len(cfg.catenary.support_x)
        cfg = replace(cfg, catenary=replace(cfg.catenary, lateral=LateralLayout(z, z, True)))
    r = simulate(cfg)
    return cfg, r, summarize(r)


@pytest.fixture(scope="module")
def planar_mb():
    return full(2)[2]


def _stats(s):
    return s["pantographs"][0]["stats"]


@pytest.mark.validation
def test_en50318_300kmh_multibody_3d_with_zero_stagger_is_the_planar_run(planar_mb):
    _, _, s = full(3, zero_stagger=True)
    a, b = _stats(s), _stats(planar_mb)
    print(f"mean {a['mean_N']:.5f} / {b['mean_N']:.5f} N, sigma {a['std_N']:.5f} / {b['std_N']:.5f} N, "
          f"uplift {s['uplift_max_mm']:.5f} / {planar_mb['uplift_max_mm']:.5f} mm")
    # the figures for the 3D model at zero stagger
    assert a["mean_N"] == pytest.approx(b["mean_N"], rel=0.005)
    assert a["std_N"] == pytest.approx(b["std_N"], rel=0.01)
    assert s["uplift_max_mm"] == pytest.approx(planar_mb["uplift_max_mm"], abs=1.0)


@pytest.mark.validation
def test_en50318_300kmh_multibody_3d_with_stagger_follows_the_zig_zag(planar_mb):
    cfg, r, s = full(3)
    a, b = _stats(s), _stats(planar_mb)
    print(f"sigma 3D {a['std_N']:.3f} N, planar {b['std_N']:.3f} N")
    assert a["std_N"] == pytest.approx(b["std_N"], rel=0.02)
    x = r.positions["multibody"]
    for st in r.strips:   # each strip at every support it passed: within 5 mm of the stagger
        passed = [(xs, z) for xs, z in zip(cfg.catenary.support_x, cfg.catenary.lateral.contact_wire)
                  if x[0] + st.x_offset <= xs <= x[-1] + st.x_offset]
        assert len(passed) >= 5
        for xs, z in passed:
            i = int(np.argmin(np.abs(x + st.x_offset - xs)))
            assert st.lateral[i] == pytest.approx(z, abs=5e-3), (st.strip, xs)
    lat = s["pantographs"][0]["lateral"]
    assert lat["off_strip_pct"] == 0.0


@pytest.mark.extended
def test_pneumatic_head_suspensions_on_the_3d_strips_run_as_in_2d():
    cfg = mb3d(distance=5.0, zero_stagger=True, newton_tolerance=1e-7)
    pneumatic = load_pantograph(PNEUMATIC)
    cfg = replace(cfg, pantographs=(replace(cfg.pantographs[0], model=pneumatic),))
    r3, r2 = simulate(cfg), simulate(replace(cfg, dimensions=2))
    for s3, s2 in zip(r3.strips, r2.strips):
        assert np.max(np.abs(s3.force - s2.force)) < 1e-5   # N
    for name in ("front_head_stroke_m", "rear_head_stroke_m"):
        a, b = r3.signals["multibody"][name], r2.signals["multibody"][name]
        assert np.ptp(b) > 1e-4 and np.max(np.abs(a - b)) < 1e-8   # the cylinders move, alike
