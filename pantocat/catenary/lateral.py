"""What a line with a lateral field adds to the vertical model: the stagger layout of each wire,
droppers inclined where the wires are offset, the closed form of the registration arms' pull-off,
and the poles for the viewer. The builder and the statics call these when the cable element has a
lateral field (:data:`pantocat.catenary.cable3d.SPATIAL`); the vertical items are the same for
every cable element.

Between supports a wire runs straight in plan view from one stagger to the next (the tension pulls
it so), so the reference shape is the planar one plus z interpolated linearly between the supports.

Closed form for the pull-off: a wire at tension T that changes direction in plan view by Δθ at a
support pulls the arm sideways with T·Δθ (2 T sin(Δθ/2) exactly); with a stagger ±s on spans L,
Δθ = 2 atan(2 s / L).
"""
from __future__ import annotations

import exudyn.itemInterface as eii
import numpy as np

from ..config.catenary import CatenaryModel
from .form_finding import FormFinding
from .geometry import LineGeometry

# lateral stiffness of a hold when the catenary file gives none (assumed: a registration arm is a
# ~1 m bar loaded along its axis; its hinge and bracket make it the order of 1e6 N/m)
DEFAULT_LATERAL_STIFFNESS = 1e6  # N/m


def lateral_layout(model: CatenaryModel, geo: LineGeometry, which: str) -> np.ndarray:
    """z (m) of every node of a wire: the stagger at the supports, straight in between."""
    stagger = getattr(model.lateral, which) if model.lateral is not None else None
    if stagger is None:
        return np.zeros_like(geo.node_x)
    if len(stagger) != len(geo.support_x):
        raise ValueError(f"{which} stagger has {len(stagger)} values for {len(geo.support_x)} supports: "
                         "change CatenaryModel.lateral with the spans")
    return np.interp(geo.node_x, geo.support_x, np.asarray(stagger, dtype=float))


def inclined_dropper_lengths(form: FormFinding, dz: np.ndarray) -> np.ndarray:
    """Unstretched lengths of droppers between wires offset laterally by ``dz`` (m, per dropper),
    from the planar (vertical) design: geometric length sqrt(gap^2 + dz^2) less the stretch under
    the force whose vertical component is the design dropper force."""
    gap = form.dropper_lengths + form.dropper_forces / form.dropper_stiffness  # vertical, stretched
    d = np.sqrt(gap ** 2 + dz ** 2)
    return d - form.dropper_forces * d / gap / form.dropper_stiffness


def inclined_form(model: CatenaryModel, geo: LineGeometry, form: FormFinding) -> FormFinding:
    """The planar design's form with its droppers made inclined where the wires are offset."""
    if not model.has_messenger:
        return form
    dz = (lateral_layout(model, geo, "messenger_wire") - lateral_layout(model, geo, "contact_wire"))[geo.dropper_nodes]
    return form.with_changes(dropper_lengths=inclined_dropper_lengths(form, dz))


def pull_off_closed_form(tension: float, z_left: float, z: float, z_right: float, l_left: float,
                         l_right: float) -> float:
    """Lateral force (N, +z) a support must exert on a wire at tension T whose plan-view direction
    changes there: T (sin θ_right - sin θ_left), θ the angle of each straight span to the track."""
    a_left = np.arctan2(z - z_left, l_left)
    a_right = np.arctan2(z_right - z, l_right)
    return float(tension * (np.sin(a_left) - np.sin(a_right)))


def draw_poles(mbs, model: CatenaryModel, geo: LineGeometry) -> None:
    """Registration arms and messenger cantilevers for the viewer (drawing only, on the ground): each
    arm from the wire's support point 1 m out to the side of its stagger, where the pole stands."""
    import exudyn.graphics as graphics  # noqa: PLC0415 - drawing only

    lines = []
    zc = lateral_layout(model, geo, "contact_wire")[geo.support_nodes]
    zm = lateral_layout(model, geo, "messenger_wire")[geo.support_nodes] if model.has_messenger else zc
    for x, z, z_mw in zip(geo.support_x, zc, zm):
        side = 1.0 if z >= 0 else -1.0
        pole = z + side * 1.2
        lines.append(graphics.Lines([[x, 0.0, z], [x, 0.15, z + side * 1.0], [x, 0.15, pole]],
                                    color=graphics.color.steelblue))
        if model.has_messenger:
            lines.append(graphics.Lines([[x, model.encumbrance, z_mw], [x, model.encumbrance + 0.1, pole],
                                         [x, -0.3, pole]], color=graphics.color.steelblue))
    mbs.AddObject(eii.ObjectGround(referencePosition=[0.0, 0.0, 0.0],
                                   visualization=eii.VObjectGround(show=True, graphicsData=lines)))
