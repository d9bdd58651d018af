"""Static equilibrium of a 3D catenary: the planar form-finding (the same first estimate and the
same dropper corrections until the CW sits at its design height at every dropper) plus the lateral
equilibrium, in which the registration arms carry the pull-off force of the zig-zag.

Closed form for the pull-off: a wire at tension T that changes direction in plan view by Δθ at a
support pulls the arm sideways with T·Δθ (2 T sin(Δθ/2) exactly); with a stagger ±s on spans L,
Δθ = 2 atan(2 s / L).
"""
from __future__ import annotations

from dataclasses import dataclass

import exudyn as exu
import numpy as np

from ..config.catenary import CatenaryModel
from .builder3d import CatenaryHandles3D, build_catenary_3d, inclined_dropper_lengths, lateral_layout
from .cable3d import Z
from .statics import HEIGHT_TOLERANCE, StaticSolution, design_start, form_find


@dataclass
class StaticSolution3D(StaticSolution):
    """A 3D catenary in static equilibrium (the planar record: its wires' cable element, the 3D one,
    gives six coordinates per node state)."""

    handles: CatenaryHandles3D

    def wire_z(self, which: str = "contact_wire") -> np.ndarray:
        """Lateral position (m) of every node of a wire."""
        wire = getattr(self.handles, which)
        q = np.asarray(self.mbs.systemData.GetODE2Coordinates())
        return q[[self.mbs.GetNodeODE2Index(n) + Z for n in wire.nodes]] + wire.reference_z

    def pull_off_forces(self, which: str = "registration_arms") -> np.ndarray:
        """Lateral force (N) each hold exerts on its wire (+: towards +z), per support."""
        return np.array([-float(np.ravel(self.mbs.GetObjectOutput(h.spring, exu.OutputVariableType.Force))[0])
                         for h in getattr(self.handles, which)])

    def dropper_inclination_deg(self) -> np.ndarray:
        geo = self.geometry
        if not len(geo.dropper_x):
            return np.zeros(0)
        dz = self.wire_z("messenger_wire")[geo.dropper_nodes] - self.wire_z("contact_wire")[geo.dropper_nodes]
        dy = (self.wire_dy("messenger_wire") - self.wire_dy("contact_wire"))[geo.dropper_nodes] + self.model.encumbrance
        return np.degrees(np.arctan2(dz, dy))


def pull_off_closed_form(tension: float, z_left: float, z: float, z_right: float, l_left: float,
                         l_right: float) -> float:
    """Lateral force (N, +z) a support must exert on a wire at tension T whose plan-view direction
    changes there: T (sin θ_right - sin θ_left), θ the angle of each straight span to the track."""
    a_left = np.arctan2(z - z_left, l_left)
    a_right = np.arctan2(z_right - z, l_right)
    return float(tension * (np.sin(a_left) - np.sin(a_right)))


def find_static_equilibrium_3d(model: CatenaryModel, element_length: float | None = None,
                               max_iterations: int = 12, tolerance: float = HEIGHT_TOLERANCE,
                               n_probes: int = 4) -> StaticSolution3D:
    """Form-finding of the 3D line: dropper lengths and support preloads that put the CW at its
    design heights, with the wires on their stagger."""
    geo, form, cw_dy, mw_dy = design_start(model, element_length)

    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    # the dropper lengths of the planar design, made inclined where the wires are offset
    if model.has_messenger:
        dz = (lateral_layout(model, geo, "messenger_wire") - lateral_layout(model, geo, "contact_wire"))[geo.dropper_nodes]
        form = form.with_changes(dropper_lengths=inclined_dropper_lengths(form, dz))
    handles = build_catenary_3d(mbs, model, geo, form, cw_dy, mw_dy, n_probes=n_probes)
    mbs.Assemble()
    sol = StaticSolution3D(model, geo, form, SC, mbs, handles, 0, cw_dy, mw_dy)
    # as in the planar form-finding; an inclined dropper changes the height by cos(angle) of its length
    return form_find(sol, f"3D catenary '{model.name}'", max_iterations, tolerance,
                     dropper_gain=lambda s: np.cos(np.radians(s.dropper_inclination_deg())))


__all__ = ["StaticSolution3D", "find_static_equilibrium_3d", "inclined_dropper_lengths", "pull_off_closed_form"]


def lateral_static_dict(sol: StaticSolution3D) -> dict:
    """The lateral part of ``static.json``: wire positions at the supports against their stagger,
    the registration-arm pull-off forces against the closed form T·Δθ, messenger holds, droppers."""
    model, geo = sol.model, sol.geometry
    xs, zs = np.asarray(model.support_x), np.asarray(model.lateral.contact_wire)
    T = model.contact_wire.tension
    closed = [pull_off_closed_form(T, zs[i - 1] if i else zs[i], zs[i], zs[i + 1] if i + 1 < len(zs) else zs[i],
                                   xs[i] - xs[i - 1] if i else 1.0, xs[i + 1] - xs[i] if i + 1 < len(zs) else 1.0)
              for i in range(len(zs))]
    z_cw = sol.wire_z("contact_wire")[geo.support_nodes]
    out = {
        "dimensions": 3,
        "cw_stagger_m": zs,
        "cw_lateral_at_supports_m": z_cw,
        "max_cw_lateral_error_mm": float(np.max(np.abs(z_cw - zs)) * 1e3),
        "registration_arm_pull_off_N": sol.pull_off_forces("registration_arms"),
        "registration_arm_pull_off_closed_form_N": closed,
        "pull_off_closed_form": "T (sin θ_left - sin θ_right), θ: plan-view angle of each span (≈ T·Δθ)",
    }
    if model.has_messenger:
        out.update({
            "mw_stagger_m": model.lateral.messenger_wire,
            "mw_lateral_at_supports_m": sol.wire_z("messenger_wire")[geo.support_nodes],
            "messenger_hold_lateral_force_N": sol.pull_off_forces("messenger_holds"),
            "dropper_inclination_deg": [list(sol.dropper_inclination_deg()[geo.dropper_span == j])
                                        for j in range(len(model.span_lengths))],
        })
    return out
