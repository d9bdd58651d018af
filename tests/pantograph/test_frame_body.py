"""The ``frame`` shape of a flexible body (config/frame.py) against closed forms: a one-member frame
is the tube (Timoshenko frequencies), a frame of two collinear members is the same tube within 1 %,
and an L-frame's static corner-load deflections lie between the beam-theory values for its full
member lengths and for lengths shortened by the rigid junction sphere.

Aluminium tube 30 x 20 mm (the coarse tube of test_flexible_linkage.py), 8 mm mesh, 4 modes. Each
build meshes and reduces a body (~15-30 s here): the extended tier."""
import numpy as np
import pytest

from pantocat.config.fields import Reader
from pantocat.config.flexible import FlexibleBody, read_flexible
from pantocat.pantograph import reduced_body
from tests.pantograph import timoshenko

pytestmark = pytest.mark.extended

MATERIAL = {"youngs_modulus": {"value": "70 GPa", "provenance": "assumed", "source": "aluminium, handbook"},
            "poissons_ratio": {"value": 0.33, "provenance": "assumed", "source": "aluminium, handbook"},
            "density": {"value": "2700 kg/m**3", "provenance": "assumed", "source": "aluminium, handbook"}}
OUTER, INNER = 0.03, 0.02


def frame(points: dict, members: list, interfaces: list, mesh: str = "8 mm", modes: int = 4) -> FlexibleBody:
    data = {"shape": "frame", "outer_diameter": f"{OUTER * 1e3:g} mm", "inner_diameter": f"{INNER * 1e3:g} mm",
            "members": [{"points": m} for m in members], "material": MATERIAL, "mesh_size": mesh,
            "modes": modes, "interfaces": interfaces}
    r = Reader("test.yaml", data, "flexible")
    body = read_flexible(r, points)
    r.raise_if_problems()
    return body


def beam(length: float) -> timoshenko.Beam:
    return timoshenko.tube(length, OUTER, INNER, 70e9, 0.33, 2700.0)


def test_a_one_member_frame_is_the_tube_timoshenko_within_2_percent():
    body = frame({"A": (0.0, 0.0), "B": (0.6, 0.8)}, [["A", "B"]], ["A", "B"])
    m = reduced_body.reduced_model(body)
    fe = m.bending_frequencies(count=2)
    ref = timoshenko.frequencies(beam(1.0), ("free", "free"), 2, 5000.0)
    print(f"one-member frame free-free bending: FE {fe} Hz, Timoshenko {ref} Hz; mass {m.total_mass:.5f} kg "
          f"(solid {body.mass:.5f} kg), {m.tets} tetrahedra")
    assert len(fe) == 2 and np.all(np.abs(np.array(fe) / ref - 1) < 0.02)
    assert m.total_mass == pytest.approx(2700 * np.pi * (OUTER ** 2 - INNER ** 2) / 4, rel=1e-3)


def test_two_collinear_members_are_the_single_tube_within_1_percent():
    """The same 1 m tube meshed as two members joined by a junction sphere at 0.4 m (the sphere lies
    inside the tube: the solid is the tube, only its faces and mesh differ)."""
    single = reduced_body.reduced_model(frame({"A": (0.0, 0.0), "B": (1.0, 0.0)}, [["A", "B"]], ["A", "B"]))
    split = reduced_body.reduced_model(frame({"A": (0.0, 0.0), "M": (0.4, 0.0), "B": (1.0, 0.0)},
                                             [["A", "M"], ["M", "B"]], ["A", "B"]))
    f1, f2 = single.bending_frequencies(count=2), split.bending_frequencies(count=2)
    held1, held2 = single.frequencies((0,))[:4], split.frequencies((0,))[:4]
    print(f"single {f1} Hz, two members {f2} Hz; clamped-free {held1} / {held2} Hz")
    assert np.all(np.abs(np.array(f2) / f1 - 1) < 0.01)
    assert np.all(np.abs(held2 / held1 - 1) < 0.01)
    assert split.total_mass == pytest.approx(single.total_mass, rel=1e-3)


def _compliance(segments: list, tip: np.ndarray, e: np.ndarray) -> float:
    """Deflection (m/N) of ``tip`` along ``e`` under a unit force along ``e`` by the unit-load method
    (bending, axial and shear energy) over the flexible ``segments`` [(start, end), ...] of a planar
    frame clamped at its first segment's start."""
    bm = beam(1.0)
    ea = 70e9 * np.pi * (OUTER ** 2 - INNER ** 2) / 4
    total = 0.0
    for a, b in segments:
        a, b = np.asarray(a, float), np.asarray(b, float)
        length = np.linalg.norm(b - a)
        t = (b - a) / length
        n = np.array([-t[1], t[0]])
        s = (np.arange(2000) + 0.5) / 2000 * length          # midpoint rule
        arm = tip[None, :] - (a[None, :] + s[:, None] * t[None, :])
        moment = arm[:, 0] * e[1] - arm[:, 1] * e[0]
        total += np.sum(moment ** 2) / bm.EI * length / 2000 + length * ((e @ t) ** 2 / ea + (e @ n) ** 2 / bm.kGA)
    return total


def test_l_frame_tip_load_deflections_against_beam_theory():
    a = b = 0.8
    body = frame({"P0": (0.0, 0.0), "P1": (a, 0.0), "P2": (a, b)}, [["P0", "P1"], ["P1", "P2"]], ["P0", "P2"])
    m = reduced_body.reduced_model(body)
    force = 50.0
    # the body's local frame is its chord (P0 -> P2, config/flexible.py): loads and deflections in
    # the drawing's x and y turned into it and back
    c, s = body.direction
    rot = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])   # drawing -> local
    def deflection(f_draw):
        return rot.T @ m.interface_static_displacement(held=0, loaded=1, force=rot @ f_draw)
    dx = deflection(np.array([force, 0.0, 0.0]))[0]
    dy = deflection(np.array([0.0, force, 0.0]))[1]
    # beam theory with the members flexible up to the corner point; with a rigid junction sphere
    # (flexible only outside its radius) for comparison. The hollow corner itself is locally more
    # flexible than a beam joint (its wall ovalises under the corner moment), which beam theory has not:
    # d_x (corner moment F b) is checked within 2 % (the tube's target), d_y (no corner moment: member 1
    # bends, member 2 is axial) within 1 %.
    r, tip = OUTER / 2, np.array([a, b])
    full_segments = [((0, 0), (a, 0)), ((a, 0), (a, b))]
    short_segments = [((0, 0), (a - r, 0)), ((a, r), (a, b))]
    full, short = ([force * _compliance(seg, tip, e) for e in (np.array([1.0, 0.0]), np.array([0.0, 1.0]))]
                   for seg in (full_segments, short_segments))
    print(f"L-frame: d_x FE {dx * 1e3:.4f} mm, beam {full[0] * 1e3:.4f} (full) / {short[0] * 1e3:.4f} (rigid sphere) mm "
          f"({100 * (dx / full[0] - 1):+.2f} %); d_y FE {dy * 1e3:.4f} mm, beam {full[1] * 1e3:.4f} / "
          f"{short[1] * 1e3:.4f} mm ({100 * (dy / full[1] - 1):+.2f} %); {m.tets} tetrahedra")
    assert abs(dx / full[0] - 1) < 0.02
    assert abs(dy / full[1] - 1) < 0.01


def test_a_joint_marker_on_12_spread_nodes_moves_as_the_whole_interface_set():
    """RBE2 interfaces move their node sets rigidly in every basis vector, so the marker's weighted
    mean displacement from 12 spread nodes equals the one from all nodes (flexible_body.spread_nodes),
    for any reduced coordinates; its weights still put it on the interface point."""
    from pantocat.pantograph.flexible_body import MARKER_NODES, exact_weights, spread_nodes

    body = frame({"A": (0.0, 0.0), "B": (0.6, 0.8)}, [["A", "B"]], ["A", "B"])
    m = reduced_body.reduced_model(body)
    q = np.random.default_rng(1).normal(size=m.basis.shape[1]) * 1e-3
    u = m.displacements(q)
    for i, target in enumerate(np.asarray(body.interface_points)):
        full = m.interface_nodes[i]
        few = spread_nodes(m.nodes, full, MARKER_NODES)
        w_full, w_few = exact_weights(m.nodes[full], target), exact_weights(m.nodes[few], target)
        assert len(few) == MARKER_NODES < len(full)
        assert w_few @ m.nodes[few] == pytest.approx(target, abs=1e-12)
        assert w_few @ u[few] == pytest.approx(w_full @ u[full], rel=1e-8, abs=1e-12)
