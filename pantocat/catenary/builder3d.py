"""Build a 3D catenary into an Exudyn system: 3D ANCF cable wires (``ObjectANCFCable``) laid on
their stagger, droppers between the two wires (inclined where the wires are offset), steady arms
that hold the contact wire vertically (as in the planar model) and laterally (the registration arm:
a lateral spring whose force is the pull-off force), messenger supports that hold the messenger
vertically and laterally.

The vertical items (tensioning, vertical supports with their preloads, dropper law) are the planar
builder's (:mod:`pantocat.catenary.builder`), applied to the same x and y coordinates of the 3D
nodes; what is new here is the lateral coordinate z. Between supports a wire runs straight in plan
view from one stagger to the next (the tension pulls it so), so the reference shape is the planar
one plus z interpolated linearly between the supports.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from ..config.catenary import CatenaryModel, WireModel
from .builder import add_droppers, add_supports, add_tensioning, coordinate_marker, nodal_extras
from .handles import CatenaryHandles, SupportHandles
from .cable3d import SPATIAL, Z, WireHandles3D
from .form_finding import FormFinding
from .geometry import LineGeometry

# lateral stiffness of a hold when the catenary file gives none (assumed: a registration arm is a
# ~1 m bar loaded along its axis; its hinge and bracket make it the order of 1e6 N/m)
DEFAULT_LATERAL_STIFFNESS = 1e6  # N/m
_HIDDEN = {'show': False, 'drawSize': -1.0, 'color': [-1.0] * 4}


@dataclass
class LateralHold:
    """A lateral spring on a wire's z at a support: a registration arm (CW) or a messenger clamp."""

    x: float
    node: int
    spring: int
    z: float  # m, the stagger it holds the wire at


@dataclass
class CatenaryHandles3D(CatenaryHandles):
    """What :func:`build_catenary_3d` created: the planar record plus the lateral holds."""

    registration_arms: list[LateralHold] = field(default_factory=list)
    messenger_holds: list[LateralHold] = field(default_factory=list)


def lateral_layout(model: CatenaryModel, geo: LineGeometry, which: str) -> np.ndarray:
    """z (m) of every node of a wire: the stagger at the supports, straight in between."""
    stagger = getattr(model.lateral, which) if model.lateral is not None else None
    if stagger is None:
        return np.zeros_like(geo.node_x)
    if len(stagger) != len(geo.support_x):
        raise ValueError(f"{which} stagger has {len(stagger)} values for {len(geo.support_x)} supports: "
                         "change CatenaryModel.lateral with the spans")
    return np.interp(geo.node_x, geo.support_x, np.asarray(stagger, dtype=float))


def _build_wire_3d(mbs, name: str, wire: WireModel, node_x: np.ndarray, height: float, profile: np.ndarray | None,
                   z: np.ndarray) -> WireHandles3D:
    """As the planar ``_build_wire``: nodes on the expected static shape, elements as long as their
    chords and pre-strained to tension T; here with the lateral position z."""
    y = height + (np.zeros_like(node_x) if profile is None else np.asarray(profile, dtype=float))
    t = np.column_stack([np.gradient(node_x), np.gradient(y), np.gradient(z)])
    t /= np.linalg.norm(t, axis=1)[:, None]
    nodes = [SPATIAL.add_node(mbs, (x, yy, zz), tt) for x, yy, zz, tt in zip(node_x, y, z, t)]
    handles = WireHandles3D(name, nodes, [], node_x, height, y, reference_z=np.asarray(z, dtype=float))
    properties = dict(massPerLength=wire.mass_per_length, bendingStiffness=wire.bending_stiffness,
                      axialStiffness=wire.axial_stiffness, bendingDamping=wire.bending_damping,
                      axialDamping=wire.axial_damping, referenceAxialStrain=-wire.tension / wire.axial_stiffness)
    drawn = {'show': True, 'radius': 0.02, 'color': [-1.0] * 4}  # the viewer shows the 3D line
    handles.elements.extend(SPATIAL.add_element(mbs, [nodes[i], nodes[i + 1]], length, properties, drawn)
                            for i, length in enumerate(handles.chords()))
    return handles


def _lateral_holds(mbs, wire: WireHandles3D, geo: LineGeometry, stiffness: float | None, damping: float,
                   ground_marker: int) -> list[LateralHold]:
    k = stiffness if stiffness is not None else DEFAULT_LATERAL_STIFFNESS
    out = []
    for x, inode in zip(geo.support_x, geo.support_nodes):
        node = wire.nodes[inode]
        m = coordinate_marker(mbs, node, Z)
        # force k q_z: the wire's reference z is the stagger, so the spring is unstressed there
        spring = mbs.AddObject(eii.ObjectConnectorCoordinateSpringDamper(
            markerNumbers=[ground_marker, m], stiffness=float(k), damping=float(damping), visualization=_HIDDEN))
        out.append(LateralHold(float(x), node, spring, float(wire.reference_z[inode])))
    return out


def inclined_dropper_lengths(form: FormFinding, dz: np.ndarray) -> np.ndarray:
    """Unstretched lengths of droppers between wires offset laterally by ``dz`` (m, per dropper),
    from the planar (vertical) design: geometric length sqrt(gap^2 + dz^2) less the stretch under
    the force whose vertical component is the design dropper force."""
    gap = form.dropper_lengths + form.dropper_forces / form.dropper_stiffness  # vertical, stretched
    d = np.sqrt(gap ** 2 + dz ** 2)
    return d - form.dropper_forces * d / gap / form.dropper_stiffness


def _draw_poles(mbs, model: CatenaryModel, geo: LineGeometry) -> None:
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


def build_catenary_3d(mbs: exu.MainSystem, model: CatenaryModel, geo: LineGeometry, form: FormFinding,
                      cw_profile: np.ndarray | None = None, mw_profile: np.ndarray | None = None,
                      n_probes: int = 1) -> CatenaryHandles3D:
    """Add the 3D catenary to ``mbs`` (not assembled). ``form.dropper_lengths`` are the (3D)
    unstretched lengths; see :func:`inclined_dropper_lengths`."""
    mbs.AddObject(eii.ObjectGround())
    gnode = mbs.AddNode(eii.NodePointGround())
    gmarker = coordinate_marker(mbs, gnode, 0)
    mid_node = int(geo.support_nodes[len(geo.support_nodes) // 2])

    cw = _build_wire_3d(mbs, "contact_wire", model.contact_wire, geo.node_x, 0.0, cw_profile,
                        lateral_layout(model, geo, "contact_wire"))
    add_tensioning(mbs, model.contact_wire, cw, gmarker, cw.nodes[mid_node])
    steady = add_supports(mbs, model.steady_arms, cw, geo, form.steady_arm_preloads, gmarker)
    arms = _lateral_holds(mbs, cw, geo, model.steady_arms.lateral_stiffness, model.steady_arms.damping, gmarker)

    mw, msup, mholds, droppers, keep = None, [], [], [], []
    if model.has_messenger:
        mw = _build_wire_3d(mbs, "messenger_wire", model.messenger_wire, geo.node_x, model.encumbrance, mw_profile,
                            lateral_layout(model, geo, "messenger_wire"))
        add_tensioning(mbs, model.messenger_wire, mw, gmarker, mw.nodes[mid_node])
        ms = model.messenger_supports
        msup = add_supports(mbs, ms, mw, geo, form.messenger_support_preloads, gmarker)
        mholds = _lateral_holds(mbs, mw, geo, ms.lateral_stiffness, ms.damping, gmarker)
        droppers = add_droppers(mbs, model, geo, form, cw, mw, keep,  # drawn: the viewer shows the 3D line
                                visualization={'show': True, 'drawSize': 0.01, 'color': [0.3, 0.3, 0.3, 1.0]})

    _draw_poles(mbs, model, geo)
    # gravity and lumped masses as in the planar builder, on the 3D node layout (the wire's cable)
    cw_extras, mw_extras = nodal_extras(model, geo, form, cw, mw)
    if mw_extras is not None:
        mw_extras.build(mbs)
    cw_extras.build(mbs)
    probe_markers = [mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=cw.elements[0], localPosition=[0.0, 0.0, 0.0]))
                     for _ in range(n_probes)]
    probe_loads = [mbs.AddLoad(eii.LoadForceVector(markerNumber=m, loadVector=[0.0, 0.0, 0.0])) for m in probe_markers]
    return CatenaryHandles3D(model, geo, cw, mw, droppers, steady, msup, probe_markers, probe_loads, gmarker, keep,
                             registration_arms=arms, messenger_holds=mholds)


__all__ = ["CatenaryHandles3D", "DEFAULT_LATERAL_STIFFNESS", "LateralHold", "SupportHandles", "build_catenary_3d",
           "inclined_dropper_lengths", "lateral_layout"]
