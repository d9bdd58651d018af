"""Static analysis of a catenary: form-finding result, heights, dropper forces, elasticity."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..catenary.defects import defect_record
from ..catenary.statics import StaticSolution, find_static_equilibrium, lateral_static_dict
from ..config.catenary import CatenaryModel


@dataclass
class StaticReport:
    solution: StaticSolution
    elasticity_x: np.ndarray       # m
    elasticity: np.ndarray         # m/N
    probe_force: float             # N
    span: int                      # index of the span sampled

    @property
    def nonuniformity(self) -> float:
        """(max - min)/(max + min) of the elasticity, as designers quote it."""
        e = self.elasticity
        return float((e.max() - e.min()) / (e.max() + e.min()))

    def to_dict(self) -> dict:
        sol, geo = self.solution, self.solution.geometry
        model = sol.model
        per_span = lambda values: [list(np.asarray(values)[geo.dropper_span == j])
                                   for j in range(len(model.span_lengths))]
        heights = sol.cw_height_at_droppers()
        return {
            "catenary": model.name,
            "file": model.file,
            "type": model.type,
            "length_m": model.length,
            "spans": len(model.span_lengths),
            "element_length_m": float(np.max(geo.element_lengths)),
            "form_finding_iterations": sol.iterations,
            "dropper_x_m": per_span(geo.dropper_x),
            "dropper_lengths_m": per_span(sol.form.dropper_lengths),
            "dropper_forces_N": per_span(sol.dropper_forces() if len(geo.dropper_x) else []),
            "cw_height_at_droppers_m": per_span(heights),
            "design_height_at_droppers_m": per_span(geo.design_height_at_droppers),
            "max_height_error_mm": sol.max_height_error() * 1e3,
            "cw_height_at_supports_m": sol.wire_dy("contact_wire")[geo.support_nodes],
            "steady_arm_preloads_N": sol.form.steady_arm_preloads,
            "messenger_support_preloads_N": sol.form.messenger_support_preloads if model.has_messenger else [],
            "elasticity_span": self.span + 1,
            "elasticity_probe_force_N": self.probe_force,
            "elasticity_mm_per_N": [{"x_m": float(x), "value": float(v * 1e3)}
                                    for x, v in zip(self.elasticity_x, self.elasticity)],
            "elasticity_nonuniformity": self.nonuniformity,
            **lateral_static_dict(sol),
            **defects_dict(sol),
            **measured_dict(sol),
        }


def measured_dict(sol: StaticSolution) -> dict:
    """``measured_profile``: the fit of the dropper lengths to a measured CW profile, its residual
    (mm, CW height minus measured) at every dropper (fitted) and at the supports (not fitted: the
    steady arms hold the wire at the support level of the design)."""
    model, geo = sol.model, sol.geometry
    if model.measured is None:
        return {}
    target = model.measured.height_at(geo.support_x) - model.contact_wire_height
    at_droppers = (sol.cw_height_at_droppers() - geo.design_height_at_droppers) * 1e3
    return {"measured_profile": {
        "file": model.measured.file,
        "residual_at_droppers_mm": [list(at_droppers[geo.dropper_span == j]) for j in range(len(model.span_lengths))],
        "max_residual_at_droppers_mm": float(np.max(np.abs(at_droppers), initial=0.0)),
        "residual_at_supports_mm": (sol.wire_dy("contact_wire")[geo.support_nodes] - target) * 1e3,
    }}


def defects_dict(sol: StaticSolution) -> dict:
    """``defects``: each defect of the line with the change of the static CW height at it (mm)
    against the same line without it (empty for a line without defects)."""
    model = sol.model
    if not model.defects or sol.healthy_cw_dy is None:
        return {}
    x, change = sol.geometry.node_x, sol.wire_dy("contact_wire") - sol.healthy_cw_dy
    out = []
    for d in model.defects:
        rec = defect_record(model, d)
        rec["static_height_change_mm"] = float(np.interp(rec["x_m"], x, change) * 1e3)
        out.append(rec)
    return {"defects": out, "max_static_height_change_mm": float(np.max(np.abs(change)) * 1e3)}


def elasticity_points(model: CatenaryModel, span: int) -> np.ndarray:
    """Supports, droppers and the mid-points between them, in one span."""
    x0 = model.support_x[span]
    pts = np.r_[0.0, np.asarray(model.dropper_positions[span]), model.span_lengths[span]] + x0
    mids = 0.5 * (pts[:-1] + pts[1:])
    return np.sort(np.r_[pts, mids])


def static_analysis(model: CatenaryModel, probe_force: float = 100.0, span: int | None = None,
                    element_length: float | None = None, progress=None, dimensions: int = 2) -> StaticReport:
    """Form-find the catenary and sample its elasticity along one span (default: the central one);
    ``dimensions=3``: the 3D line (stagger, registration arms, ``catenary/lateral.py``)."""
    sol = find_static_equilibrium(model, element_length, dimensions=dimensions)
    span = len(model.span_lengths) // 2 if span is None else span
    xs = elasticity_points(model, span)
    values = []
    for x in xs:
        values.append(sol.uplift_under_force(float(x), probe_force) / probe_force)
        if progress is not None:
            progress(1)
    return StaticReport(sol, xs, np.array(values), probe_force, span)
