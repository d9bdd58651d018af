"""The geometry of a finished run, frame by frame, read from its folder: what the renderer draws and
the VTK export writes.

A run folder holds ``geometry.json`` (written from ``RunResult.drawing``, see solver/drawing.py)
and the coordinates per output time: ``solution.sol`` (Exudyn solvers) or ``frames.npz`` (the fast
solver). Each node kind has one small reader from (reference, coordinates) to a position; a 3D
wire (``point3d``) only needs its reader, nothing else here changes.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from ..errors import PantocatError

GEOMETRY = "geometry.json"
FRAMES = "frames.npz"


def _point2d(ref: np.ndarray, q: np.ndarray, col: np.ndarray) -> np.ndarray:
    """ANCF 2D cable node (x, y, x', y'): the first two coordinates are the displacement."""
    return np.column_stack([ref[:, 0] + q[col], ref[:, 1] + q[col + 1], np.zeros(len(col))])


def _point3d(ref: np.ndarray, q: np.ndarray, col: np.ndarray) -> np.ndarray:
    """3D cable node (x, y, z, slopes): the first three coordinates are the displacement."""
    return ref[:, :3] + np.column_stack([q[col], q[col + 1], q[col + 2]])


def _height2d(ref: np.ndarray, q: np.ndarray, col: np.ndarray) -> np.ndarray:
    """Fast solver: one vertical displacement per node; x stays at the reference."""
    return np.column_stack([ref[:, 0], ref[:, 1] + q[col], np.zeros(len(col))])


def _vertical1d(ref: np.ndarray, q: np.ndarray, col: np.ndarray) -> np.ndarray:
    """Lumped mass on a vertical 1D coordinate."""
    return np.column_stack([ref[:, 0], ref[:, 1] + q[col], np.zeros(len(col))])


NODE_READERS: dict[str, Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]] = {
    "point2d": _point2d, "point3d": _point3d, "height2d": _height2d, "vertical1d": _vertical1d,
    "rigid2d": _point2d,  # (x, y, angle): the position is the first two, like a cable node
    "rigid3d": _point3d,  # (x, y, z, three angles): the position is the first three
}


def positions(kind: str, reference, q: np.ndarray, columns) -> np.ndarray:
    """World positions (n, 3) of nodes of one kind from the frame's coordinates ``q``."""
    ref = np.asarray(reference, dtype=float).reshape(len(columns), -1)
    return NODE_READERS[kind](ref, np.asarray(q, dtype=float), np.asarray(columns, dtype=int))


@dataclass
class Wire:
    name: str
    kind: str
    columns: np.ndarray
    reference: np.ndarray
    static_y: np.ndarray        # m, unloaded static height per node: the uplift's zero
    axial_stiffness: float      # N
    tension: float              # N, design tension (reference axial strain -T/EA)

    def points(self, q: np.ndarray) -> np.ndarray:
        return positions(self.kind, self.reference, q, self.columns)

    def axial_force(self, p: np.ndarray) -> np.ndarray:
        """Axial force (N) per node from the chord stretch of the elements next to it: EA (l/L - 1)
        + T, L the element's reference chord (laid at tension T). The mean of the two neighbours."""
        ref = self.reference[:, :2]
        L = np.hypot(*np.diff(ref, axis=0).T)
        l = np.linalg.norm(np.diff(p, axis=0), axis=1)
        n_el = self.axial_stiffness * (l / L - 1.0) + self.tension
        out = np.empty(len(p))
        out[0], out[-1] = n_el[0], n_el[-1]
        out[1:-1] = 0.5 * (n_el[:-1] + n_el[1:])
        return out


@dataclass
class Pantograph:
    name: str
    x0: float
    speed: float
    nodes: list[dict]

    def points(self, q: np.ndarray, t: float) -> np.ndarray:
        """Positions of its nodes at time t: Exudyn models keep the pantograph at x0 (the contact
        point moves along the wire), so the picture moves it with the train."""
        if not self.nodes:
            return np.zeros((0, 3))
        p = np.vstack([positions(n["kind"], [n["reference"]], q, [n["column"]]) for n in self.nodes])
        p[:, 0] += self.speed * t
        return p


@dataclass
class RunGeometry:
    folder: Path
    dimension: int
    wires: list[Wire]
    supports: list[dict]
    droppers: np.ndarray        # (n, 2): contact-wire node, messenger-wire node
    pantographs: list[Pantograph]
    time: np.ndarray            # s, output times
    coordinates: np.ndarray     # (frames, columns)

    @property
    def frames(self) -> int:
        return len(self.time)

    def wire(self, name: str) -> Wire:
        return next(w for w in self.wires if w.name == name)

    def support_points(self, frame: int) -> np.ndarray:
        q = self.coordinates[frame]
        pts = {w.name: w.points(q) for w in self.wires}
        return np.array([pts[s["wire"]][s["node"]] for s in self.supports]).reshape(-1, 3)


def has_pictures(folder: str | Path) -> bool:
    return (Path(folder) / GEOMETRY).is_file()


def _coordinates(folder: Path, source: str) -> tuple[np.ndarray, np.ndarray]:
    path = folder / source
    if not path.is_file():
        raise PantocatError(f"{path}: not found; geometry.json says the frames are in {source}")
    if source == FRAMES:
        with np.load(path) as data:
            return np.asarray(data["time"]), np.asarray(data["coordinates"])
    from exudyn.utilities import LoadSolutionFile

    sol = LoadSolutionFile(str(path), verbose=False)
    data = np.asarray(sol["data"])
    n = int(sol["columnsExported"][0])
    return data[:, 0], data[:, 1:1 + n]


def load_run_geometry(folder: str | Path) -> RunGeometry:
    """Geometry and frames of a run folder; a folder without them -> one message saying why."""
    folder = Path(folder)
    if not (folder / "summary.json").is_file():
        raise PantocatError(f"{folder}: not a finished run (no summary.json); make one with "
                            f"'pantocat run SIM.yaml --out {folder}'")
    if not has_pictures(folder):
        raise PantocatError(f"{folder}: no {GEOMETRY} (runs with 'output: solution_file: false', or made before "
                            "pictures existed, have nothing to draw); run it again with the solution file on")
    g = json.loads((folder / GEOMETRY).read_text())
    time, q = _coordinates(folder, g["source"])
    wires = [Wire(w["name"], w["kind"], np.asarray(w["columns"], dtype=int), np.asarray(w["reference"], dtype=float),
                  np.asarray(w["static_y"], dtype=float), float(w["axial_stiffness_N"]), float(w["tension_N"]))
             for w in g["wires"]]
    pantos = [Pantograph(p["name"], float(p["x0"]), float(p["speed"]), p["nodes"]) for p in g["pantographs"]]
    return RunGeometry(folder, int(g["dimension"]), wires, g["supports"],
                       np.asarray(g["droppers"], dtype=int).reshape(-1, 2), pantos, time, q)


def write_drawing(drawing: dict, out: Path) -> list[Path]:
    """geometry.json (and the fast solver's frames.npz) into a run folder, atomically."""
    from .output import atomic_path, write_json

    files = []
    geometry = {k: v for k, v in drawing.items() if k != "frames"}
    if "frames" in drawing:
        frames = drawing["frames"]

        def save(p: Path) -> None:
            with open(p, "wb") as fh:
                np.savez_compressed(fh, time=frames["time"], coordinates=frames["coordinates"])

        files.append(atomic_path(out / FRAMES, save))
    else:
        (out / FRAMES).unlink(missing_ok=True)
    files.append(write_json(out / GEOMETRY, geometry))
    return files
