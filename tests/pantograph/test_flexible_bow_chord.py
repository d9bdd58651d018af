"""A flexible bow whose chord (first interface to last, its FE frame's x axis) is not level: the
strips' slides are turned from the interface markers' FE frame back to the bow's frame
(bodies3d.sliding_strip ``seat_angle``), so listing the same interfaces in another order gives the
same pantograph. The rigid file with only its bow flexible (the partially flexible file's bow),
interfaces once with the level chord SR-SF, once with the chord E-SF at -70 deg. Extended: each new
interface order builds its reduced body once (~30-60 s).

Measured: settled heights equal within 1e-8 m, forces within 2e-5, |dK|/|K| 1e-5 at 2, 7.2 and 20 Hz;
with the slides left in the chord frame (the fix undone) the strips settled 37 mm high and 27 mm
low with 1 866 N and 1 313 N in the stand-in springs (against 35 N)."""
import copy

import exudyn as exu
import numpy as np
import pytest
import yaml

from pantocat.config.multibody import read_multibody
from pantocat.config.pantograph import pantograph_mapping
from pantocat.pantograph import build_pantograph
from pantocat.pantograph.flexible_body import frame_angle
from pantocat.pantograph.multibody import install_pre_step
from pantocat.studies.frf import frf_time_domain
from tests.conftest import MODELS

from .wire import add_wire_springs, dynamic_settings

pytestmark = pytest.mark.extended

PLAIN = MODELS / "pantographs" / "generic-highspeed-multibody.yaml"
PARTIAL = MODELS / "pantographs" / "generic-highspeed-multibody-flexible-partial.yaml"
LEVEL = ["SR", "H", "E", "BC", "SF"]
SLANTED = ["E", "SR", "H", "BC", "SF"]


def _flexible_bow(interfaces: list[str], tmp_path):
    data = yaml.safe_load(PLAIN.read_text())
    partial = pantograph_mapping(PARTIAL)  # the partial file is a variant: its merged content
    data["points"]["BC"] = partial["points"]["BC"]
    bow = copy.deepcopy(next(b for b in partial["bodies"] if b["name"] == "bow"))
    bow["flexible"]["interfaces"] = interfaces
    data["bodies"] = [bow if b["name"] == "bow" else b for b in data["bodies"]]
    return read_multibody(data, str(tmp_path / f"bow-{'-'.join(interfaces)}.yaml"))


@pytest.fixture(scope="module")
def bows(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("chord")
    return _flexible_bow(LEVEL, tmp), _flexible_bow(SLANTED, tmp)


def _settled(model) -> tuple[np.ndarray, np.ndarray]:
    """Strip heights (m) and the wire stand-in's spring forces (N, tension +) after 0.3 s: the flexible
    bow settles under the strip loads from its rigid twin's start."""
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    keep: list = []
    h = build_pantograph(mbs, model, name="p", x0=0.0, speed=0.0, head_height=5.3, keep=keep, dimensions=3)
    springs = add_wire_springs(mbs, h, h.static_strip_forces)
    install_pre_step(mbs, [h])
    mbs.Assemble()
    mbs.SolveDynamic(dynamic_settings(0.3, 1e-3, spectral_radius=0.5))
    heights = np.array([s.height(mbs)[0] for s in h.strips])
    forces = np.array([float(mbs.GetObjectOutput(k, exu.OutputVariableType.Force)) for k in springs])
    return heights, forces


def test_slanted_chord_gives_the_level_chords_static_state_and_frf(bows):
    level, slanted = bows
    assert abs(frame_angle(level.body("bow").flexible)) < 1e-9
    assert np.degrees(frame_angle(slanted.body("bow").flexible)) == pytest.approx(-70.0, abs=1.0)
    (y0, f0), (y1, f1) = _settled(level), _settled(slanted)
    print(f"settled strips: level {y0} m {f0} N, slanted {y1} m {f1} N")
    np.testing.assert_allclose(y1, y0, atol=2e-5)
    np.testing.assert_allclose(f1, f0, rtol=5e-3)
    freqs = np.array([2.0, 7.2, 20.0])
    k0 = frf_time_domain(level, freqs).dynamic_stiffness
    k1 = frf_time_domain(slanted, freqs).dynamic_stiffness
    print(f"FRF at {freqs} Hz: level {np.abs(k0).round(0)}, slanted {np.abs(k1).round(0)} N/m, "
          f"|dK|/|K| {np.abs(k1 - k0) / np.abs(k0)}")
    np.testing.assert_allclose(np.abs(k1 - k0) / np.abs(k0), 0.0, atol=5e-3)
