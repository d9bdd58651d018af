"""Pictures of a run without a display: frames from Exudyn's software ray tracer
(``SC.renderer.RedrawAndGetImage(useRaytracer=True)``, no OpenGL context needed), an animation
(imageio + ffmpeg) and a still at the instant of the maximum contact force.

The scene is a ground object whose ``graphicsDataUserFunction`` returns the current frame's
geometry (post/geometry.py): wires, droppers, supports and the pantograph moved along the line.
The drawing is orthographic and exaggerated vertically, both stated on the frame:
    y_drawn = S * y_0 + F * (y - y_0)
with y_0 the height at the first output time (the start state), S the height scale of the line and
F the factor on the vertical motion from that state (both relative to the horizontal scale).
"""
from __future__ import annotations

import json
import os
import shutil
import tempfile
import time as _time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from ..errors import PantocatError
from .geometry import RunGeometry, load_run_geometry

MARKER_RGB = (255, 0, 255)   # the followed pantograph's head: a colour nothing else uses
_COLOURS = {"contact_wire": [0.85, 0.1, 0.1, 1.0], "messenger_wire": [0.1, 0.3, 0.85, 1.0]}
_GREY, _BLACK, _PANTO = [0.55, 0.55, 0.55, 1.0], [0.1, 0.1, 0.1, 1.0], [0.2, 0.2, 0.2, 1.0]
_MAGENTA = [1.0, 0.0, 1.0, 1.0]


@dataclass(frozen=True)
class Camera:
    """Orthographic camera of Exudyn's renderer: the frame is 2 * half_height_m high (measured:
    centerPoint maps to the image centre, ``zoom`` is the half height in metres)."""

    center_x: float
    center_y: float
    half_height_m: float
    width_px: int
    height_px: int

    def project(self, x, y) -> tuple[np.ndarray, np.ndarray]:
        """Pixel column and row (row 0 at the top) of drawn coordinates (x, y)."""
        s = self.height_px / (2.0 * self.half_height_m)
        return (self.width_px / 2 + (np.asarray(x) - self.center_x) * s,
                self.height_px / 2 - (np.asarray(y) - self.center_y) * s)


@dataclass(frozen=True)
class Exaggeration:
    height_scale: float = 6.0     # S: heights of the line at rest
    motion_factor: float = 20.0   # F: vertical motion from the start state

    def y(self, y, y0):
        return self.height_scale * np.asarray(y0) + self.motion_factor * (np.asarray(y) - np.asarray(y0))

    def label(self) -> str:
        return f"vertical: heights x{self.height_scale:g}, motion from start state x{self.motion_factor:g}"


@dataclass
class RenderOptions:
    width_px: int = 1280
    height_px: int = 720
    view_width_m: float = 40.0
    look_ahead: float = 0.2         # share of the view ahead of the pantograph's centre
    pantograph: str | None = None   # followed pantograph; default: the leading one
    every: int = 1                  # every n-th output time
    start_s: float | None = None
    end_s: float | None = None
    exaggeration: Exaggeration = Exaggeration()
    animation: str = "mp4"          # mp4 | gif | none
    fps: float = 25.0
    keep_frames: bool = False       # also write every frame as PNG into OUT/frames/


class RunSeries:
    """The time series a frame's caption and the still need (timeseries.csv, summary.json)."""

    def __init__(self, folder: Path):
        import csv

        with open(folder / "timeseries.csv", newline="") as fh:
            rows = list(csv.reader(fh))
        self.columns = {name: np.array([float(r[i]) for r in rows[1:]]) for i, name in enumerate(rows[0])}
        self.summary = json.loads((folder / "summary.json").read_text())

    def at(self, name: str, t: float) -> float:
        return float(np.interp(t, self.columns["time_s"], self.columns[name]))

    def head_height(self, pantograph: str, t: float) -> float:
        """Highest strip height (m) of a pantograph at time t."""
        cols = [c for c in self.columns if c.startswith(f"{pantograph}_") and c.endswith("_strip_height_m")]
        return max(self.at(c, t) for c in cols)


def _scene(geo: RunGeometry, frame: int, ex: Exaggeration, base: dict, series: "RunSeries") -> tuple[list, dict]:
    """Graphics of one frame and the drawn positions of every pantograph head. A pantograph whose
    bodies are not in the frames (co-simulation: the solution file holds the catenary) is drawn
    from the time series: its head at the highest strip height."""
    import exudyn.graphics as gr

    q, t = geo.coordinates[frame], float(geo.time[frame])
    g, drawn = [], {}
    wire_pts = {}
    for w in geo.wires:
        p = w.points(q)
        y = ex.y(p[:, 1], base[w.name][:, 1])
        wire_pts[w.name] = np.column_stack([p[:, 0], y, np.zeros(len(p))])
        g.append(gr.Lines(wire_pts[w.name].tolist(), color=_COLOURS.get(w.name, _BLACK)))
    if len(geo.droppers) and "messenger_wire" in wire_pts:
        cw, mw = wire_pts["contact_wire"], wire_pts["messenger_wire"]
        for i, j in geo.droppers:
            g.append(gr.Lines([cw[i].tolist(), mw[j].tolist()], color=_GREY))
    for s in geo.supports:
        x, y, _ = wire_pts[s["wire"]][s["node"]]
        g.append(gr.Brick(centerPoint=[x, y + 0.25, -0.1], size=[0.2, 0.5, 0.05], color=_BLACK))
    cw0 = base["contact_wire"]
    for p in geo.pantographs:
        x_p = p.x0 + p.speed * t
        pts = p.points(q, t)
        if len(pts):
            rest = base[p.name][:, 1]
        else:
            pts = np.array([[x_p, series.head_height(p.name, t), 0.0]])
            rest = np.array([series.head_height(p.name, float(geo.time[0]))])
        y = _pantograph_y(pts[:, 1], rest, float(np.interp(x_p, cw0[:, 0], cw0[:, 1])), ex)
        head = int(np.argmax(pts[:, 1]))  # the highest node: the head (lumped) or a strip (multibody)
        drawn[p.name] = (x_p, float(y[head]))
        roof = float(np.min(y)) - 0.8
        x_mid = drawn[p.name][0]
        g.append(gr.Lines([[x_mid, roof, 0.0], [x_mid, float(y[head]), 0.0]], color=_PANTO))
        g.append(gr.Brick(centerPoint=[x_mid, roof - 0.1, 0.0], size=[3.0, 0.2, 0.1], color=_PANTO))
        for k, (x, yy) in enumerate(zip(pts[:, 0], y)):
            if k != head:
                g.append(gr.Brick(centerPoint=[float(x), float(yy), 0.0], size=[0.5, 0.3, 0.1], color=_PANTO))
        g.append(gr.Brick(centerPoint=[drawn[p.name][0], drawn[p.name][1], 0.05], size=[1.6, 0.35, 0.1],
                          color=_MAGENTA))
    return g, drawn


def _pantograph_y(y: np.ndarray, rest: np.ndarray, wire_rest: float, ex: Exaggeration) -> np.ndarray:
    """Drawn heights of a pantograph's nodes. Its head moves with the wire, so its start state is the
    wire's start height under it (``wire_rest``, at the pantograph's current position): head and
    wire then meet in the picture. The other nodes keep their offsets from the head at rest
    (scaled by S) and their motion relative to the head (scaled by F)."""
    head = int(np.argmax(y))
    head_drawn = ex.y(y[head], wire_rest)
    return head_drawn + ex.y(y - y[head], rest - rest[head])


def caption(img: np.ndarray, lines: list[str]) -> np.ndarray:
    """The image with ``lines`` of text written at its top left."""
    from PIL import Image, ImageDraw, ImageFont

    im = Image.fromarray(img)
    d = ImageDraw.Draw(im)
    size = max(12, img.shape[0] // 36)
    try:
        font = ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1
        font = ImageFont.load_default()
    y = size // 2
    for text in lines:
        d.text((size // 2, y), text, fill=(0, 0, 0), font=font)
        y += int(1.3 * size)
    return np.asarray(im)


class ExudynRayTracer:
    """Exudyn's software ray tracer on a scene that a Python function fills per frame."""

    def __init__(self, width_px: int, height_px: int):
        import exudyn as exu
        import exudyn.itemInterface as eii

        self.SC = exu.SystemContainer()
        mbs = self.SC.AddSystem()
        self.graphics: list = []
        mbs.AddObject(eii.ObjectGround(visualization=eii.VObjectGround(
            graphicsDataUserFunction=lambda mbs_, item: self.graphics)))
        mbs.Assemble()
        vs = self.SC.visualizationSettings
        vs.view0.window.renderWindowSize = [width_px, height_px]
        vs.view0.window.showComputationInfo = False
        vs.view0.scene.drawCoordinateSystem = False
        vs.view0.scene.drawWorldBasis = False
        vs.general.showSolutionInformation = False
        vs.general.showSolverInformation = False
        vs.general.showSolverTime = False
        vs.general.backgroundColor = [1.0, 1.0, 1.0, 1.0]
        vs.raytracer.numberOfThreads = max(1, min(os.cpu_count() or 1, 4))
        self.mbs = mbs

    def image(self, graphics: list, camera: Camera) -> np.ndarray:
        self.graphics = graphics
        self.SC.renderer.SetState({"centerPoint": [camera.center_x, camera.center_y, 0.0],
                                   "zoom": camera.half_height_m, "maxSceneSize": 1.0})
        img = self.SC.renderer.RedrawAndGetImage(useRaytracer=True)
        if img is None or img.ndim != 3:
            raise PantocatError("Exudyn's ray tracer returned no image")
        return np.ascontiguousarray(img[:, :, :3])


def frames_to_render(geo: RunGeometry, opt: RenderOptions) -> np.ndarray:
    t = geo.time
    sel = np.ones(len(t), bool)
    if opt.start_s is not None:
        sel &= t >= opt.start_s - 1e-12
    if opt.end_s is not None:
        sel &= t <= opt.end_s + 1e-12
    idx = np.flatnonzero(sel)[::max(1, opt.every)]
    if len(idx) and idx[-1] != np.flatnonzero(sel)[-1]:
        idx = np.append(idx, np.flatnonzero(sel)[-1])  # the last image is the last output time
    return idx


def max_force_time(series: RunSeries, name: str) -> float:
    """Time of the largest filtered contact force of ``name`` in the analysis section."""
    x = series.columns[f"{name}_position_m"]
    f = series.columns[f"{name}_force_filtered_N"]
    a, b = series.summary["analysis_section_m"]
    sel = (x >= a) & (x <= b)
    if not sel.any():
        sel = np.ones_like(x, bool)
    return float(series.columns["time_s"][np.flatnonzero(sel)[np.argmax(f[sel])]])


def check_render_inputs(folder: str | Path, opt: RenderOptions) -> tuple[RunGeometry, RunSeries, str]:
    geo = load_run_geometry(folder)
    names = [p.name for p in geo.pantographs]
    name = opt.pantograph or max(geo.pantographs, key=lambda p: p.x0).name
    if name not in names:
        raise PantocatError(f"--pantograph {name!r}: not in this run; allowed: {', '.join(names)}")
    if opt.animation not in ("mp4", "gif", "none"):
        raise PantocatError(f"--animation {opt.animation!r}: allowed: mp4, gif, none")
    if len(frames_to_render(geo, opt)) == 0:
        raise PantocatError(f"--from/--to: no output time between them; the run has {geo.time[0]:g}-{geo.time[-1]:g} s")
    return geo, RunSeries(Path(folder)), name


def render_run(folder: str | Path, out: str | Path, opt: RenderOptions = RenderOptions(),
               progress=None) -> dict:
    """Frames of a run folder into ``out``: animation, still at the maximum force, render.json."""
    geo, series, name = check_render_inputs(folder, opt)
    out = Path(out)
    ex = opt.exaggeration
    base = {w.name: w.points(geo.coordinates[0]) for w in geo.wires}
    base.update({p.name: p.points(geo.coordinates[0], 0.0) for p in geo.pantographs})
    rest = [ex.y(base[w.name][:, 1], base[w.name][:, 1]) for w in geo.wires]
    follow = next(p for p in geo.pantographs if p.name == name)
    if len(base[name]):
        rest.append(ex.y(base[name][:, 1], base[name][:, 1]) - 0.8)
    lo, hi = float(min(r.min() for r in rest)), float(max(r.max() for r in rest))
    half = 0.5 * opt.view_width_m * opt.height_px / opt.width_px
    center_y = 0.5 * (lo + hi)
    rt = ExudynRayTracer(opt.width_px, opt.height_px)
    label = series.summary.get("name", "")
    out.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=".render-", dir=out))  # same file system: files move in by rename
    frames_meta = []

    def draw(k: int) -> np.ndarray:
        t = float(geo.time[k])
        x = follow.x0 + follow.speed * t
        cam = Camera(x + opt.look_ahead * opt.view_width_m, center_y, half, opt.width_px, opt.height_px)
        g, drawn = _scene(geo, k, ex, base, series)
        t0 = _time.perf_counter()
        img = rt.image(g, cam)
        seconds = _time.perf_counter() - t0
        force = series.at(f"{name}_force_N", t)
        img = caption(img, [f"{label}", f"t = {t:.3f} s   x = {x:.2f} m ({name})   contact force {force:.1f} N",
                             ex.label()])
        frames_meta.append({"frame": int(k), "time_s": t, "camera": asdict(cam), "head_drawn": drawn.get(name),
                            "render_s": seconds})
        return img

    try:
        idx = frames_to_render(geo, opt)
        if opt.keep_frames:
            (tmp / "frames").mkdir()
        wall_per_frame = _render_frames(draw, idx, tmp, opt, progress)
        t_max = max_force_time(series, name)
        k_max = int(np.argmin(np.abs(geo.time - t_max)))
        save_png(draw(k_max), tmp / "still_max_force.png")
        seconds = [f["render_s"] for f in frames_meta]
        meta = {"run": str(Path(folder)), "pantograph": name, "renderer": "exudyn ray tracer (RedrawAndGetImage)",
                "size_px": [opt.width_px, opt.height_px], "exaggeration": asdict(ex),
                "frames": frames_meta[:-1], "still": {"frame": k_max, "time_s": float(geo.time[k_max]),
                                                      "max_force_time_s": t_max, **frames_meta[-1]},
                # ray tracer alone, and everything per frame (scene, caption, encoding, PNG if kept)
                "seconds_per_frame": float(np.mean(seconds)), "wall_seconds_per_frame": wall_per_frame,
                "animation": opt.animation}
        (tmp / "render.json").write_text(json.dumps(meta, indent=2) + "\n")
        _move_into(tmp, out)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return meta


def _render_frames(draw, idx, tmp: Path, opt: RenderOptions, progress) -> float:
    """Draw the frames ``idx`` into the animation (and PNGs if kept); the wall seconds per frame."""
    writer = _animation_writer(tmp, opt)
    t_loop = _time.perf_counter()
    for n, k in enumerate(idx):
        img = draw(int(k))
        if writer is not None:
            writer.append_data(img)
        if opt.keep_frames:
            save_png(img, tmp / "frames" / f"frame_{n:05d}.png")
        if progress is not None:
            progress(n + 1, len(idx))
    if writer is not None:
        writer.close()
    return (_time.perf_counter() - t_loop) / len(idx)


def _animation_writer(tmp: Path, opt: RenderOptions):
    if opt.animation == "none":
        return None
    import imageio.v2 as imageio

    if opt.animation == "gif":
        return imageio.get_writer(tmp / "animation.gif", mode="I", duration=1.0 / opt.fps, loop=0)
    return imageio.get_writer(tmp / "animation.mp4", fps=opt.fps, codec="libx264", quality=7,
                              macro_block_size=8, ffmpeg_log_level="error")


def save_png(img: np.ndarray, path: Path) -> None:
    """An RGB array as a PNG file."""
    from PIL import Image

    Image.fromarray(img).save(path)


def _move_into(tmp: Path, out: Path) -> None:
    """Every file of ``tmp`` into ``out``, each by one rename (render.json last)."""
    out.mkdir(parents=True, exist_ok=True)
    if (tmp / "frames").is_dir():
        shutil.rmtree(out / "frames", ignore_errors=True)
        os.replace(tmp / "frames", out / "frames")
    for f in sorted(tmp.iterdir(), key=lambda p: p.name == "render.json"):
        os.replace(f, out / f.name)
