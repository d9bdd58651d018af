"""The defects of a real line (``defects:`` in a catenary file) applied to its form-found design.

A line is installed to its design and then deviates from it: the form-finding (``statics``) finds
the dropper lengths and preloads of the healthy line, and the defects act on that design — a
dropper of the wrong length or broken, an arm set too high, a heavy clamp, a worn range of the
contact wire, a stagger error, a kink. Each defect changes the form (dropper lengths, stiffness,
preloads), the contact wire's elements (mass, bending, axial stiffness), its lumped masses or its
static loads; the builder takes all of them from here, so every model built on the static state
(the monolithic ANCF line, the linearised wires, the fast solver's matrices) has the same defects.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..config.catenary import CatenaryModel, Defect, LateralLayout
from .form_finding import FormFinding
from .geometry import LineGeometry


def healthy(model: CatenaryModel) -> CatenaryModel:
    """The same line without its defects (same mesh: ``line_geometry`` is given the defective model)."""
    return replace(model, defects=())


def dropper_index(model: CatenaryModel, span: int, dropper: int) -> int:
    """Index in the line's dropper arrays of dropper ``dropper`` (1-based) of span ``span`` (1-based)."""
    return sum(len(p) for p in model.dropper_positions[:span - 1]) + dropper - 1


def steady_arm_stiffness(model: CatenaryModel) -> np.ndarray:
    """Vertical stiffness (N/m) of the steady arm at every support, with the ``steady_arm`` defects."""
    k = np.full(len(model.support_x), float(model.steady_arms.stiffness))
    for d in model.defects:
        if d.type == "steady_arm" and d.stiffness is not None:
            k[d.support - 1] = d.stiffness
    return k


def defect_form(model: CatenaryModel, form: FormFinding) -> FormFinding:
    """The healthy design's form with the dropper and steady-arm defects."""
    lengths = np.array(form.dropper_lengths, dtype=float)
    stiffness = np.array(form.dropper_stiffness, dtype=float)
    preloads = np.array(form.steady_arm_preloads, dtype=float)
    k_arm = steady_arm_stiffness(model)
    for d in model.defects:
        if d.type == "dropper_length":
            lengths[dropper_index(model, d.span, d.dropper)] += d.error
        elif d.type == "dropper_missing":  # a broken dropper carries no force, taut or slack
            stiffness[dropper_index(model, d.span, d.dropper)] = 0.0
        elif d.type == "steady_arm":  # the arm's ground point raised by the error
            preloads[d.support - 1] += k_arm[d.support - 1] * d.error
    return form.with_changes(dropper_lengths=lengths, dropper_stiffness=stiffness, steady_arm_preloads=preloads)


def lateral_with_errors(model: CatenaryModel) -> LateralLayout | None:
    """The stagger as installed: the design's plus the ``stagger_error`` at their supports."""
    lat = model.lateral
    errors = [d for d in model.defects if d.type == "stagger_error"]
    if lat is None or not errors:
        return lat
    cw = list(lat.contact_wire)
    for d in errors:
        cw[d.support - 1] += d.error
    return replace(lat, contact_wire=tuple(cw), given=True)


@dataclass(frozen=True)
class WireSections:
    """Per contact-wire element: factors on the design's mass per length, axial stiffness and
    bending stiffness, and the added bending stiffness (N m^2) of the point masses' clamps."""

    mass: np.ndarray
    axial: np.ndarray
    bending: np.ndarray
    added_bending: np.ndarray

    def changed(self) -> np.ndarray:
        return (self.mass != 1.0) | (self.axial != 1.0) | (self.bending != 1.0) | (self.added_bending != 0.0)


def wire_sections(model: CatenaryModel, geo: LineGeometry) -> WireSections:
    """Wear: a worn section r = A/A0 carries r of the mass and of EA and r^2 of EI (a solid round
    section keeps its shape: I ~ A^2); the tension is the balance weight's and does not change."""
    mid = 0.5 * (geo.node_x[:-1] + geo.node_x[1:])
    n = len(mid)
    mass, axial, bending, added = np.ones(n), np.ones(n), np.ones(n), np.zeros(n)
    for d in model.defects:
        if d.type == "wear":
            on = (mid > d.position) & (mid < d.end)
            mass[on] *= d.remaining_section
            axial[on] *= d.remaining_section
            bending[on] *= d.remaining_section ** 2
        elif d.type == "point_mass" and d.bending_stiffness > 0:
            on = np.abs(mid - d.position) < d.length / 2
            added[on] += d.bending_stiffness
    return WireSections(mass, axial, bending, added)


def point_masses(model: CatenaryModel, geo: LineGeometry) -> list[tuple[int, float]]:
    """(CW node index, kg) of every point mass (the mesh has a node at each: ``line_geometry``)."""
    return [(int(np.argmin(np.abs(geo.node_x - d.position))), d.mass) for d in model.defects if d.type == "point_mass"]


def kinks(model: CatenaryModel, geo: LineGeometry) -> list[tuple[int, float]]:
    """(CW element index, kink angle rad) of every ``height_step``: the element right of its position."""
    return [(int(np.clip(np.searchsorted(geo.node_x, d.position + 1e-9) - 1, 0, len(geo.node_x) - 2)), d.angle)
            for d in model.defects if d.type == "height_step"]


def defect_x(model: CatenaryModel, d: Defect) -> float:
    """Where along the line a defect sits (m): its dropper, support, position or the middle of its range."""
    if d.type in ("dropper_length", "dropper_missing"):
        return model.support_x[d.span - 1] + model.dropper_positions[d.span - 1][d.dropper - 1]
    if d.type in ("steady_arm", "stagger_error"):
        return model.support_x[d.support - 1]
    if d.type == "wear":
        return 0.5 * (d.position + d.end)
    return d.position


def defect_record(model: CatenaryModel, d: Defect) -> dict:
    """A defect as ``static.json`` lists it: its type, where, its size (SI units, 1-based indices)."""
    keys = {"dropper_length": ("span", "dropper", "error"), "dropper_missing": ("span", "dropper"),
            "point_mass": ("position", "mass", "bending_stiffness", "length"),
            "wear": ("position", "end", "remaining_section"), "steady_arm": ("support", "error", "stiffness"),
            "stagger_error": ("support", "error"), "height_step": ("position", "angle")}[d.type]
    names = {"position": "position_m", "end": "end_m", "error": "error_m", "mass": "mass_kg",
             "bending_stiffness": "bending_stiffness_N_m2", "length": "length_m",
             "stiffness": "stiffness_N_per_m", "angle": "angle_rad"}
    if d.type == "wear":
        names["position"] = "start_m"
    out = {"type": d.type, "x_m": defect_x(model, d)}
    out.update({names.get(k, k): getattr(d, k) for k in keys})
    return out
