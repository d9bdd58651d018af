"""A run as a ParaView time series: one ``.vtu`` per output time (meshio) and a ``.pvd`` that lists
them, so ParaView opens one file.

Per output time: the wires as polylines (point data ``uplift_m``: height above the unloaded static
state, the uplift of EN 50317 at a support; ``axial_force_N`` from the elements' chord stretch),
the droppers as lines, the supports and the pantograph bodies as vertices (the pantograph moved
along the line with the train). Cell data ``part`` says which is which (see PARTS).
"""
from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from ..errors import PantocatError
from .geometry import RunGeometry, load_run_geometry

FORMATS = ("vtk",)
PARTS = {"contact_wire": 0, "messenger_wire": 1, "dropper": 2, "support": 3, "pantograph": 4}


def frame_mesh(geo: RunGeometry, frame: int):
    """The meshio.Mesh of one output time."""
    import meshio

    q, t = geo.coordinates[frame], float(geo.time[frame])
    points, uplift, force, cells, part = [], [], [], [], []
    start = {}
    n = 0
    for w in geo.wires:
        p = w.points(q)
        start[w.name] = n
        points.append(p)
        uplift.append(p[:, 1] - w.static_y)
        force.append(w.axial_force(p))
        idx = n + np.arange(len(p))
        cells.append(("line", np.column_stack([idx[:-1], idx[1:]])))
        part.append(np.full(len(p) - 1, PARTS.get(w.name, 0)))
        n += len(p)
    if len(geo.droppers) and "messenger_wire" in start:
        d = geo.droppers
        cells.append(("line", np.column_stack([start["contact_wire"] + d[:, 0], start["messenger_wire"] + d[:, 1]])))
        part.append(np.full(len(d), PARTS["dropper"]))
    if geo.supports:
        s = np.array([start[s["wire"]] + s["node"] for s in geo.supports])
        cells.append(("vertex", s[:, None]))
        part.append(np.full(len(s), PARTS["support"]))
    for pg in geo.pantographs:
        p = pg.points(q, t)
        if not len(p):
            continue
        points.append(p)
        uplift.append(np.full(len(p), np.nan))  # not a wire
        force.append(np.full(len(p), np.nan))
        cells.append(("vertex", (n + np.arange(len(p)))[:, None]))
        part.append(np.full(len(p), PARTS["pantograph"]))
        n += len(p)
    return meshio.Mesh(np.vstack(points), cells,
                       point_data={"uplift_m": np.concatenate(uplift), "axial_force_N": np.concatenate(force)},
                       cell_data={"part": [np.asarray(v, dtype=np.int32) for v in part]})


def _pvd(entries: list[tuple[float, str]]) -> str:
    rows = "\n".join(f'    <DataSet timestep="{t!r}" group="" part="0" file={quoteattr(f)}/>' for t, f in entries)
    return ('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">\n'
            f"  <Collection>\n{rows}\n  </Collection>\n</VTKFile>\n")


def export_run(folder: str | Path, out: str | Path, fmt: str = "vtk", progress=None) -> Path:
    """Write ``out/run.pvd`` and ``out/run_NNNNN.vtu``; returns the .pvd path. Files are written
    into a temporary folder in ``out`` and moved in once all exist (the .pvd last)."""
    if fmt not in FORMATS:
        raise PantocatError(f"--format {fmt!r}: unknown; allowed: {', '.join(FORMATS)}")
    geo = load_run_geometry(folder)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=".export-", dir=out))
    try:
        entries = []
        for k in range(geo.frames):
            name = f"run_{k:05d}.vtu"
            frame_mesh(geo, k).write(tmp / name, file_format="vtu", binary=True)
            entries.append((float(geo.time[k]), name))
            if progress is not None:
                progress(k + 1, geo.frames)
        (tmp / "run.pvd").write_text(_pvd(entries), encoding="utf-8")
        for f in sorted(tmp.iterdir(), key=lambda p: p.suffix == ".pvd"):
            os.replace(f, out / f.name)
        names = {f for _, f in entries}
        for old in out.glob("run_*.vtu"):  # from an earlier export of a longer run
            if old.name not in names:
                old.unlink()
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return out / "run.pvd"
