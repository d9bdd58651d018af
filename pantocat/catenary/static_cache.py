"""The static state of a catenary, cached on disk by a hash of what the static solve depends on.

The form-finding (``statics.find_static_equilibrium``: several Exudyn static solves of the ANCF
line, planar or 3D) is the same for every run of a study on one line. Its outcome is small: the form (dropper
lengths and forces, support preloads) and the ODE2 coordinates of the solved system. A cache hit
rebuilds the same Exudyn system from the same geometry and the cached form (the same items, so the
same coordinate order), then writes the cached coordinates back as its initial and current state:
the returned :class:`StaticSolution` is live, as an uncached one (later static work, e.g. the
pantographs' point loads, runs on it), and reproduces it bit for bit. The last two solutions of a
process are kept in memory too, so a warm worker of a sweep does not even rebuild them.

Key: SHA-256 of the catenary model record (provenance left out: it changes no number), the element
length, the dimensions (the cable element), the form-finding tolerance and iteration limit, the versions of this layout, pantocat and
Exudyn. Files: ``<key>.npz`` (arrays) and ``<key>.json`` (key material and the array digest), each
written atomically; a file that does not load or whose digest does not match is solved again and
rewritten, never trusted. Folder: ``$PANTOCAT_CACHE`` (default ``~/.cache/pantocat``);
``PANTOCAT_CACHE=off`` turns the cache off.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import tempfile
from pathlib import Path

import exudyn as exu
import numpy as np

from ..cache import cache_folder
from ..config.catenary import CatenaryModel
from .builder import build_catenary
from .cable3d import cable_element
from .statics import HEIGHT_TOLERANCE, StaticSolution, design_start, find_static_equilibrium

_LIVE: dict[tuple[str, int], StaticSolution] = {}  # this process's last solutions: a warm worker reuses them
_LIVE_SIZE = 2
LAYOUT_VERSION = 2  # bump when what is stored or how the system is rebuilt changes
_FORM_ARRAYS = ("dropper_lengths", "dropper_stiffness", "dropper_mass", "dropper_forces", "steady_arm_preloads",
                "messenger_support_preloads", "messenger_height_at_droppers")


def _record(obj):
    """A model record as JSON data (floats by repr: a changed last digit is a changed model)."""
    if dataclasses.is_dataclass(obj):
        return {f.name: _record(getattr(obj, f.name)) for f in dataclasses.fields(obj) if f.name != "provenance"}
    if isinstance(obj, (list, tuple, np.ndarray)):
        return [_record(v) for v in obj]
    if isinstance(obj, (float, np.floating)):
        return repr(float(obj))
    return obj


def static_key(model: CatenaryModel, element_length: float | None, max_iterations: int = 12,
               tolerance: float = HEIGHT_TOLERANCE, dimensions: int = 2) -> tuple[str, dict]:
    """(hex digest, the key material) of a static solve."""
    from .. import __version__

    material = {"model": _record(model), "element_length": _record(element_length), "dimensions": dimensions,
                "max_iterations": max_iterations, "tolerance": repr(float(tolerance)),
                "layout": LAYOUT_VERSION, "pantocat": __version__, "exudyn": exu.__version__}
    text = json.dumps(material, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest(), material


def _digest(arrays: dict[str, np.ndarray]) -> str:
    h = hashlib.sha256()
    for name in sorted(arrays):
        a = np.ascontiguousarray(arrays[name])
        h.update(name.encode() + str(a.dtype).encode() + str(a.shape).encode() + a.tobytes())
    return h.hexdigest()


def atomic_write(path: Path, write) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=path.parent)
    os.close(fd)
    try:
        write(tmp)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _store(folder: Path, key: str, material: dict, sol: StaticSolution) -> None:
    arrays = {name: np.asarray(getattr(sol.form, name), dtype=float) for name in _FORM_ARRAYS}
    arrays["ode2"] = np.asarray(sol.mbs.systemData.GetODE2Coordinates(), dtype=float)
    arrays["iterations"] = np.array([sol.iterations])
    meta = {"key": key, "material": material, "digest": _digest(arrays)}

    def npz(tmp):
        with open(tmp, "wb") as fh:
            np.savez(fh, **arrays)

    atomic_write(folder / f"{key}.npz", npz)  # the npz first: a json names a complete npz only
    atomic_write(folder / f"{key}.json", lambda tmp: Path(tmp).write_text(json.dumps(meta), encoding="utf-8"))


def _load(folder: Path, key: str) -> dict[str, np.ndarray] | None:
    """The cached arrays, or None if absent, unreadable or not matching their digest."""
    try:
        meta = json.loads((folder / f"{key}.json").read_text(encoding="utf-8"))
        with np.load(folder / f"{key}.npz", allow_pickle=False) as z:
            arrays = {name: z[name] for name in z.files}
    except Exception:  # missing, truncated, not JSON, not npz: solve again
        return None
    if meta.get("key") != key or meta.get("digest") != _digest(arrays):
        return None
    return arrays


def _rebuild(model: CatenaryModel, element_length: float | None, n_probes: int, dimensions: int,
             arrays: dict[str, np.ndarray]) -> StaticSolution | None:
    """The live static solution from cached arrays, as find_static_equilibrium builds it."""
    # the wires' reference profiles come from the first estimate, as in the solve
    geo, start, cw_dy, mw_dy = design_start(model, element_length)
    form = start.with_changes(**{name: arrays[name] for name in _FORM_ARRAYS})
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    handles = build_catenary(mbs, model, geo, form, cw_dy, mw_dy, n_probes=n_probes, cable=cable_element(dimensions))
    mbs.Assemble()
    q = arrays["ode2"]
    if len(q) != mbs.systemData.ODE2Size():
        return None
    for configuration in (exu.ConfigurationType.Initial, exu.ConfigurationType.Current):
        mbs.systemData.SetODE2Coordinates(q, configuration=configuration)
    return StaticSolution(model, geo, form, SC, mbs, handles, int(arrays["iterations"][0]), cw_dy, mw_dy)


def cached_static_equilibrium(model: CatenaryModel, element_length: float | None = None,
                              n_probes: int = 4, dimensions: int = 2) -> StaticSolution:
    """``find_static_equilibrium(model, element_length, n_probes=n_probes, dimensions=dimensions)``,
    solved once per model, mesh and dimension and then read from the cache folder."""
    folder = cache_folder()
    if folder is None:
        return find_static_equilibrium(model, element_length, n_probes=n_probes, dimensions=dimensions)
    key, material = static_key(model, element_length, dimensions=dimensions)
    live = _LIVE.get((key, n_probes))
    if live is not None:  # solvers leave a static solution as they found it (registry.simulate)
        return live
    arrays = _load(folder, key)
    sol = _rebuild(model, element_length, n_probes, dimensions, arrays) if arrays is not None else None
    if sol is None:
        sol = find_static_equilibrium(model, element_length, n_probes=n_probes, dimensions=dimensions)
        try:
            _store(folder, key, material, sol)
        except OSError:  # a read-only or full disk costs the next run a solve, not this one its result
            pass
    if len(_LIVE) >= _LIVE_SIZE:
        _LIVE.pop(next(iter(_LIVE)))
    _LIVE[(key, n_probes)] = sol
    return sol
