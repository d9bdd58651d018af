"""Static 3D line: CW height at droppers, lateral position at the supports, registration-arm
pull-off against the closed form T·Δθ, inclined droppers, and zero stagger against the planar line."""
import json
from dataclasses import replace

import numpy as np
import pytest

from pantocat.catenary import static_cache
from pantocat.catenary.lateral import pull_off_closed_form
from pantocat.catenary.statics import find_static_equilibrium, lateral_static_dict
from pantocat.config.catenary import LateralLayout, load_catenary
from tests.conftest import run_cli
from tests.conftest import MODELS


def find_static_equilibrium_3d(model):
    return find_static_equilibrium(model, dimensions=3)


def en_line(spans: int = 4, cw=None, mw=None):
    m = load_catenary(MODELS / "catenaries" / "en50318-2002.yaml")
    m = replace(m, span_lengths=m.span_lengths[:spans], dropper_positions=m.dropper_positions[:spans],
                presag_at_droppers=m.presag_at_droppers[:spans])
    cw = m.lateral.contact_wire[:spans + 1] if cw is None else tuple(cw)
    return replace(m, lateral=LateralLayout(cw, cw if mw is None else tuple(mw), True))


@pytest.fixture(scope="module")
def zigzag():
    return find_static_equilibrium_3d(en_line())


def test_cw_height_at_droppers_within_1_mm(zigzag):
    assert zigzag.max_height_error() < 1e-3


def test_cw_lateral_position_at_each_support_within_1_mm_of_its_stagger(zigzag):
    z = zigzag.wire_z("contact_wire")[zigzag.geometry.support_nodes]
    assert np.max(np.abs(z - np.array(zigzag.model.lateral.contact_wire))) < 1e-3


def test_pull_off_at_the_arms_is_t_times_the_change_of_angle(zigzag):
    d = lateral_static_dict(zigzag)
    f, closed = np.array(d["registration_arm_pull_off_N"]), np.array(d["registration_arm_pull_off_closed_form_N"])
    T, s, L = 20e3, 0.2, 60.0
    assert closed[1] == pytest.approx(-T * 2 * np.sin(np.arctan(2 * s / L)))  # the closed form itself
    assert f == pytest.approx(closed, rel=0.02)
    print("pull-off", np.round(f, 1), "closed form", np.round(closed, 1))


def test_closed_form_of_a_straight_wire_is_zero():
    assert pull_off_closed_form(20e3, 0.2, 0.0, -0.2, 60.0, 60.0) == pytest.approx(0.0, abs=1e-9)


def test_messenger_on_the_track_centre_gives_inclined_droppers_and_keeps_the_heights():
    m = en_line(3, mw=(0.0,) * 4)
    sol = find_static_equilibrium_3d(m)
    assert sol.max_height_error() < 1e-3
    incl = sol.dropper_inclination_deg()
    assert np.max(np.abs(incl)) > 5.0  # 0.2 m over ~1.1 m at the first dropper
    # inclined droppers pull the CW towards the messenger on the centre line, as the tension of the
    # zig-zag does: the arms hold more than T·Δθ
    d = lateral_static_dict(sol)
    assert abs(d["registration_arm_pull_off_N"][1]) > 1.05 * abs(d["registration_arm_pull_off_closed_form_N"][1])
    z = sol.wire_z("messenger_wire")[sol.geometry.support_nodes]
    assert np.max(np.abs(z)) < 1e-3


def test_zero_stagger_gives_the_planar_line():
    m = en_line(3, cw=(0.0,) * 4)
    s3, s2 = find_static_equilibrium_3d(m), find_static_equilibrium(m)
    assert np.max(np.abs(s3.wire_dy() - s2.wire_dy())) < 1e-5
    assert np.max(np.abs(s3.wire_z())) < 1e-9
    assert s3.dropper_forces() == pytest.approx(s2.dropper_forces(), rel=1e-4)
    assert s3.uplift_under_force(90.0, 100.0) == pytest.approx(s2.uplift_under_force(90.0, 100.0), rel=1e-4)


def test_static_command_in_3d_writes_the_pull_off_forces(tmp_path):
    out = tmp_path / "s"
    r = run_cli("static", str(MODELS / "catenaries" / "tram-trolley-30m.yaml"), "--dimensions", "3", "--out", str(out),
                cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    d = json.loads((out / "static.json").read_text())
    assert d["dimensions"] == 3 and len(d["registration_arm_pull_off_N"]) == len(d["cw_stagger_m"])
    assert "arm pull-off" in r.stdout


def test_the_3d_static_state_comes_from_the_cache_on_the_second_call(tmp_path, monkeypatch):
    monkeypatch.setenv("PANTOCAT_CACHE", str(tmp_path))
    m = en_line(3)
    solves = []
    solve = static_cache.find_static_equilibrium
    monkeypatch.setattr(static_cache, "find_static_equilibrium", lambda *a, **k: solves.append(k) or solve(*a, **k))
    static_cache._LIVE.clear()
    try:
        first = static_cache.cached_static_equilibrium(m, n_probes=1, dimensions=3)
        static_cache._LIVE.clear()  # as a new process: from the file
        second = static_cache.cached_static_equilibrium(m, n_probes=1, dimensions=3)
        assert [k["dimensions"] for k in solves] == [3]
        assert second.system is not first.system and second.dimensions == 3
        q1, q2 = (np.asarray(s.mbs.systemData.GetODE2Coordinates()) for s in (first, second))
        assert len(q1) == 6 * (len(first.handles.contact_wire.nodes) + len(first.handles.messenger_wire.nodes))
        assert np.array_equal(q1, q2)
        assert np.array_equal(second.wire_z(), first.wire_z())
        assert np.array_equal(second.pull_off_forces(), first.pull_off_forces())
        assert np.abs(second.pull_off_forces()).max() > 100.0  # the zig-zag's, not an unloaded line's
        planar = static_cache.cached_static_equilibrium(m, n_probes=1)
        assert planar.dimensions == 2 and len(solves) == 2  # the planar line is another key
    finally:
        static_cache._LIVE.clear()
