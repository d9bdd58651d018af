"""Bushings between the strips and the head suspension (issue 12): the strip on a held bow against
the closed forms of two springs in series and of a 2-DOF chain, the stiff-bushing limit against
the file without bushings, and the high-frequency effect against the chain's dynamic stiffness."""
import copy

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np
import pytest
import yaml
from scipy.linalg import eigh

from pantocat.config.multibody import StripBushing, read_multibody
from pantocat.config.pantograph import load_pantograph, pantograph_mapping
from pantocat.exudyn_settings import quiet_settings
from pantocat.pantograph import bodies2d, bodies3d
from pantocat.pantograph.multibody import linkage_static_settings
from pantocat.pantograph.strip_seat import StripSeat, add_strip
from pantocat.studies.frf import frf_time_domain
from tests.conftest import MODELS

PLAIN = MODELS / "pantographs" / "generic-highspeed-multibody.yaml"
BUSHED = MODELS / "pantographs" / "generic-highspeed-multibody-bushings.yaml"


@pytest.fixture(scope="module")
def bushed():
    return load_pantograph(BUSHED)


def _held_bow_rig(kind, strip, contact_share: float):
    """One strip on a bow held to the ground (seat at the origin, slide along y), built as the
    pantograph builds it; returns (mbs, strip items, keep)."""
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    ground = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=mbs.AddNode(eii.NodePointGround()), coordinate=0))
    bow = kind.held_frame(mbs, np.zeros(3), np.zeros(kind.COORDINATES), ground)
    seat = StripSeat(np.zeros(2), np.array([0.0, 1.0]), strip.height, 0.0,
                     lambda rigid: bow.marker(np.zeros(2), rigid))
    keep: list = [sc]
    items = add_strip(mbs, kind, strip, seat, lambda n: np.zeros(n), contact_share, keep)
    return mbs, items, keep


def _y(mbs, node) -> float:
    return float(mbs.GetNodeOutput(node, exu.OutputVariableType.Coordinates)[1])


@pytest.mark.parametrize("kind", [bodies2d, bodies3d], ids=["2d", "3d"])
def test_static_deflection_is_spring_box_and_bushing_in_series(bushed, kind):
    """Preloaded for a contact share F that the wire does not apply, the strip rises by
    F (1/k_s + 1/k_b) and the carrier by F / k_s; pushed down by F it stays where it was built."""
    strip = bushed.strip_bodies[0]
    k_s, k_b, share = strip.suspension.stiffness, strip.bushing.stiffness, 36.0
    for load, rise_strip, rise_carrier in ((0.0, share * (1 / k_s + 1 / k_b), share / k_s), (-share, 0.0, 0.0)):
        mbs, items, keep = _held_bow_rig(kind, strip, share)
        mbs.AddLoad(eii.LoadCoordinate(markerNumber=items.marker, load=load))
        mbs.Assemble()
        assert mbs.SolveStatic(linkage_static_settings())
        carrier, node = items.nodes
        assert _y(mbs, node) == pytest.approx(rise_strip, rel=1e-6, abs=1e-9)
        assert _y(mbs, carrier) == pytest.approx(rise_carrier, rel=1e-6, abs=1e-9)
    print(f"strip rise {1e3 * share * (1 / k_s + 1 / k_b):.3f} mm for {share} N (k_s {k_s:g}, k_b {k_b:g} N/m)")


def test_held_bow_frequencies_are_the_two_dof_chain(bushed):
    """Linearised (Exudyn ComputeODE2Eigenvalues, constraints projected out) against the roots of
    det(K - w^2 M) = 0 of carrier on the spring box and strip on the bushing."""
    strip = bushed.strip_bodies[0]
    k_s, k_b, m_c, m = strip.suspension.stiffness, strip.bushing.stiffness, strip.bushing.carrier_mass, strip.mass
    mbs, items, keep = _held_bow_rig(bodies3d, strip, 36.0)
    mbs.Assemble()
    freqs, _ = mbs.ComputeODE2Eigenvalues(quiet_settings(), convert2Frequencies=True)
    freqs = np.sort(np.asarray(freqs, float))
    lam = eigh(np.array([[k_s + k_b, -k_b], [-k_b, k_b]]), np.diag([m_c, m]), eigvals_only=True)
    closed = np.sqrt(lam) / (2 * np.pi)
    print(f"held bow: Exudyn {freqs[freqs > 0.01][:2]} Hz, closed form {closed} Hz")
    np.testing.assert_allclose(freqs[freqs > 0.01][:2], closed, rtol=1e-4)
    assert closed[0] < np.sqrt(k_s / m) / (2 * np.pi)   # softer in series and heavier: below the plain strip's


def _stiff_bushing(path, stiffness: float, carrier_mass: float, tmp_path):
    data = yaml.safe_load(path.read_text())
    for s in data["head"]["strips"]:
        s["bushing"] = {key: {"value": value, "provenance": "assumed", "source": "limit test"}
                        for key, value in (("stiffness", f"{stiffness} N/m"), ("damping", "0 N*s/m"),
                                           ("carrier_mass", f"{carrier_mass} kg"))}
    return read_multibody(data, str(tmp_path / "stiff.yaml"))


def test_very_stiff_bushing_gives_the_frf_without_one(tmp_path):
    plain = load_pantograph(PLAIN)
    stiff = _stiff_bushing(PLAIN, 1e8, 1e-3, tmp_path)
    assert stiff.strip_bodies[0].bushing == StripBushing(1e8, 0.0, 1e-3)
    f = np.array([2.0, 7.2, 20.0, 40.0])
    k0 = frf_time_domain(plain, f).dynamic_stiffness
    k1 = frf_time_domain(stiff, f).dynamic_stiffness
    print("|K| plain", np.abs(k0).round(0), "stiff bushing", np.abs(k1).round(0))
    np.testing.assert_allclose(np.abs(k1 - k0) / np.abs(k0), 0.0, atol=0.01)


def test_bushing_changes_the_high_frequency_stiffness_as_the_chain_predicts(bushed):
    """At 40 Hz the bow hardly moves (6 kg behind 2 x 3.5 kN/m): the FRF's change from the file
    without bushings is, per strip, the carrier chain's Z_b (Z_s - m_c w^2) / (Z_b + Z_s - m_c w^2)
    in place of the spring box's Z_s (Z = k + i w c), within a few % of that change."""
    plain = load_pantograph(PLAIN)
    f = np.array([40.0])
    w = 2 * np.pi * f[0]
    s = bushed.strip_bodies[0]
    z_s = s.suspension.stiffness + 1j * w * s.suspension.damping
    z_b = s.bushing.stiffness + 1j * w * s.bushing.damping
    m_c = s.bushing.carrier_mass
    predicted = 2 * (z_b * (z_s - m_c * w ** 2) / (z_b + z_s - m_c * w ** 2) - z_s)
    change = frf_time_domain(bushed, f).dynamic_stiffness[0] - frf_time_domain(plain, f).dynamic_stiffness[0]
    print(f"40 Hz: change of K {change:.0f} N/m, chain {predicted:.0f} N/m")
    assert abs(change - predicted) < 0.05 * abs(predicted)


def test_bushing_values_read_with_provenance(bushed):
    s = bushed.strip_bodies[1]
    assert s.bushing == StripBushing(5.0e4, 100.0, 0.4)
    assert s.moving_mass == pytest.approx(2.2)
    assert bushed.provenance["head.strips[1].bushing.stiffness"].label == "assumed"


@pytest.mark.parametrize("key, value, message", [
    ("stiffness", "-5e4 N/m", "bushing.stiffness.value: must be > 0"),
    ("stiffness", "5e4", "bushing.stiffness.value: '5e4' needs a unit"),
    ("damping", "-1 N*s/m", "bushing.damping.value: must be >= 0"),
    ("carrier_mass", "0 kg", "bushing.carrier_mass.value: must be > 0"),
])
def test_bad_bushing_value_refused_with_file_and_key(key, value, message):
    data = pantograph_mapping(BUSHED)  # the bushings file is a variant: its merged content
    bad = copy.deepcopy(data)
    bad["head"]["strips"][0]["bushing"][key]["value"] = value
    from pantocat.errors import ConfigError
    with pytest.raises(ConfigError) as exc:
        read_multibody(bad, "bad.yaml")
    probs = [str(p) for p in exc.value.problems]
    assert any(p.startswith(f"bad.yaml: head.strips[0].{message}") for p in probs), probs
