"""``pantocat frf``: the dynamic impedance of a pantograph at its strips written to files, and for a
model that is not a lumped chain already, the identified equivalent 3-mass model."""
from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from ..config.pantograph import load_pantograph
from .frf import DEFAULT_FREQUENCIES, frf, frf_lumped, frf_method, write_frf
from .frf_cost import check_frf
from .frf_points import STRIPS, check_point, frf_at
from .identify import identify_three_mass, write_lumped_yaml


def frf_command(pantograph_path: str, out_dir: str, identify: bool = True,
                frequencies: np.ndarray | None = None, progress=None, point: str = STRIPS) -> dict:
    """``pantocat frf PANTOGRAPH.yaml --out DIR``: FRF files, and for a multibody model the
    identified equivalent 3-mass model (``equivalent-3mass.yaml``) with its fit error.
    ``frequencies`` (Hz): where (default: ``frf.DEFAULT_FREQUENCIES``, 0.5-20 Hz); ``progress(f)``
    after each frequency of a time-domain FRF. ``point``: where it is driven (``--point``: the strips,
    the knee, the upper arm or a point of the file, ``frf_points``); elsewhere than at the strips
    the files are ``frf-<point>.*`` and no 3-mass model is identified."""
    model = load_pantograph(pantograph_path)
    check_point(model, point)   # an unknown name: exit 2 before anything is built
    check_frf(model, DEFAULT_FREQUENCIES if frequencies is None else frequencies)  # before the rig is built
    if point != STRIPS:
        return _point_command(model, pantograph_path, out_dir, point, frequencies, progress)
    result = frf(model, frequencies, progress=progress)
    out = Path(out_dir)
    summary: dict = {"pantograph": model.name, "file": str(pantograph_path), "type": model.type,
                     "frequencies_Hz": [float(result.frequencies[0]), float(result.frequencies[-1])],
                     "points": len(result.frequencies)}
    if result.fit_residual is not None:
        summary["max_force_fit_residual"] = float(np.max(result.fit_residual))
    compare = None
    if identify and frf_method(model).identify:
        ident = identify_three_mass(result, model)
        path = write_lumped_yaml(ident, out / "equivalent-3mass.yaml")
        compare = frf_lumped(ident.model, result.frequencies)
        compare = dataclasses.replace(compare, name="equivalent 3-mass")
        summary.update({"equivalent_yaml": str(path), "fit_error_percent": ident.max_error_percent,
                        "phase_error_deg": ident.max_phase_error_deg,
                        "equivalent": ident.parameters})
    files = write_frf(result, out, compare=compare)
    summary["files"] = [str(p) for p in files] + ([summary["equivalent_yaml"]] if "equivalent_yaml" in summary else [])
    return summary


def _point_command(model, pantograph_path: str, out_dir: str, point: str, frequencies, progress) -> dict:
    result = frf_at(model, point, frequencies, progress=progress)
    files = write_frf(result, Path(out_dir), stem=f"frf-{point}")
    summary = {"pantograph": model.name, "file": str(pantograph_path), "type": model.type, "point": point,
               "frequencies_Hz": [float(result.frequencies[0]), float(result.frequencies[-1])],
               "points": len(result.frequencies), "files": [str(p) for p in files]}
    if result.fit_residual is not None:
        summary["max_force_fit_residual"] = float(np.max(result.fit_residual))
    return summary
