"""`pantocat render`: headless frames from Exudyn's ray tracer show the pantograph where the time
series puts it, through the camera each frame states."""
import json

import numpy as np
import pytest
from PIL import Image

from pantocat.post.geometry import load_run_geometry
from pantocat.post.render import MARKER_RGB, Camera, Exaggeration, RenderOptions, RunSeries, max_force_time, render_run

from .pictures import short_run

STUDIES = {"lumped, Exudyn": "en50318-300kmh", "lumped, fast solver": "en50318-300kmh-fast",
           "multibody, Exudyn": "en50318-300kmh-multibody", "lumped, Exudyn, 3D": "en50318-300kmh-3d"}


# the planar lumped runs in the README's tier, the multibody and 3D ones (~10 s each) in the extended
EXTENDED = ("multibody, Exudyn", "lumped, Exudyn, 3D")


@pytest.fixture(scope="module", params=[pytest.param(k, marks=[pytest.mark.extended] if k in EXTENDED else [])
                                        for k in STUDIES])
def rendered(request, tmp_path_factory):
    run = tmp_path_factory.mktemp("run")
    short_run(STUDIES[request.param], run, distance=15.0)
    meta = render_run(run, run / "render", RenderOptions(every=6, keep_frames=True, animation="gif"))
    return run, meta


def marker_centre(png) -> tuple[float, float]:
    img = np.asarray(Image.open(png).convert("RGB")).astype(int)
    mask = np.all(np.abs(img - np.array(MARKER_RGB)) < 60, axis=2)
    assert mask.sum() > 50, "no pantograph marker in the frame"
    rows, cols = np.nonzero(mask)
    return cols.mean(), rows.mean()


def expected_pixel(run, meta: dict, frame_meta: dict) -> tuple[float, float]:
    """The followed pantograph's head projected with the frame's camera: position and strip height
    from timeseries.csv, drawn about the contact wire's start height there (the stated exaggeration)."""
    series = RunSeries(run)
    name = meta["pantograph"]
    heights = [c for c in series.columns if c.startswith(name) and c.endswith("_strip_height_m")]
    t = frame_meta["time_s"]
    x, y = series.at(f"{name}_position_m", t), max(series.at(c, t) for c in heights)
    geo = load_run_geometry(run)
    cw0 = geo.wire("contact_wire").points(geo.coordinates[0])
    ex = Exaggeration(**meta["exaggeration"])
    return Camera(**frame_meta["camera"]).project(x, ex.y(y, np.interp(x, cw0[:, 0], cw0[:, 1])))


def test_first_and_last_frame_show_the_pantograph_where_the_time_series_puts_it(rendered):
    run, meta = rendered
    frames = sorted((run / "render" / "frames").glob("frame_*.png"))
    assert len(frames) == len(meta["frames"]) >= 3
    for png, fm in ((frames[0], meta["frames"][0]), (frames[-1], meta["frames"][-1])):
        got, want = marker_centre(png), expected_pixel(run, meta, fm)
        assert np.hypot(got[0] - want[0], got[1] - want[1]) < 3.0, (png.name, got, want)
    assert meta["frames"][-1]["time_s"] == pytest.approx(json.loads((run / "summary.json").read_text())
                                                         ["simulated_time_s"])


def test_the_frames_change_over_time_and_the_animation_has_every_frame(rendered):
    import imageio.v3 as iio

    run, meta = rendered
    frames = sorted((run / "render" / "frames").glob("frame_*.png"))
    first, last = (np.asarray(Image.open(f).convert("RGB")).astype(int) for f in (frames[0], frames[-1]))
    assert np.mean(np.abs(first - last)) > 0.5
    assert first.shape == (720, 1280, 3)
    assert len(iio.imread(run / "render" / "animation.gif")) == len(frames)


def test_the_still_is_at_the_maximum_filtered_force(rendered):
    run, meta = rendered
    series = RunSeries(run)
    t_max = max_force_time(series, meta["pantograph"])
    f = series.columns[f"{meta['pantograph']}_force_filtered_N"]
    assert series.at(f"{meta['pantograph']}_force_filtered_N", t_max) == pytest.approx(f.max())
    assert abs(meta["still"]["time_s"] - t_max) <= 0.005 + 1e-9  # nearest output time (10 ms apart)
    assert (run / "render" / "still_max_force.png").is_file()


def test_frames_are_1280x720_and_their_cost_is_recorded(rendered):
    """The cost per frame is a figure of docs/pictures.md (measured on an idle machine), not a timed test."""
    _, meta = rendered
    assert meta["size_px"] == [1280, 720]
    assert meta["seconds_per_frame"] > 0.0
