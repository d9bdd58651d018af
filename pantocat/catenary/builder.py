"""Build a catenary into an Exudyn system: ANCF cable wires, slack droppers, supports; in 3D also
the wires' stagger and the lateral holds at the supports (registration arms, messenger clamps).

One builder for every cable element: it asks the element (``cable2d.PLANAR``, ``cable3d.SPATIAL``)
for the node layout, the chord lengths and whether the wire has a lateral field; the vertical items
(tensioning, vertical supports with their preloads, dropper law, gravity and lumped masses) act on
the same x and y coordinates of either node.

Everything that a later run needs (a re-targetable probe load for elasticity, the node and
element indices for the contact) is created here, before ``Assemble``: Exudyn throws a static
state away when a system is assembled again.
"""
from __future__ import annotations

from dataclasses import replace

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np
from exudyn.utilities import CreateSymbolicUserFunction

from ..config.catenary import CatenaryModel, SupportModel, WireModel
from .cable2d import PLANAR, PlanarCable
from .defects import WireSections, kinks, lateral_with_errors, point_masses, steady_arm_stiffness, wire_sections
from .form_finding import FormFinding
from .geometry import LineGeometry
from .handles import CatenaryHandles, DropperHandles, LateralHold, SupportHandles, WireHandles
from .lateral import DEFAULT_LATERAL_STIFFNESS, draw_poles, lateral_layout
from .linearised import WireTangent, add_linear_wire

esym = exu.symbolic
_HIDDEN = {'show': False, 'drawSize': -1.0, 'color': [-1.0] * 4}


def dropper_law(mbs, symbolic: bool, keep: list):
    """Tension-only spring law: compiled (symbolic) by default, Python for debugging."""
    if not symbolic:
        return _tension_only_python
    uf = CreateSymbolicUserFunction(mbs, _tension_only, 'springForceUserFunction',
                                    itemTypeName='ObjectConnectorSpringDamper')
    keep.append(uf)  # the expression tree must outlive the system
    return uf


def _tension_only(mbs, t, itemNumber, deltaL, deltaL_t, stiffness, damping, force):
    # a dropper pulls but never pushes
    return esym.IfThenElse(deltaL > 0, stiffness * deltaL + damping * deltaL_t, esym.Real(0))


def _build_wire(mbs, name: str, wire: WireModel, node_x: np.ndarray, height: float, profile: np.ndarray | None,
                cable: PlanarCable = PLANAR, z: np.ndarray | None = None, with_elements: bool = True,
                sections: WireSections | None = None, reduced_integration: bool = False) -> WireHandles:
    """Nodes are placed on ``height + profile`` (the expected static shape; laterally on ``z`` where
    the cable has a lateral field), with element lengths equal to the chords, so the wire starts at
    tension T with droppers vertical: a straight reference would shorten the sagging messenger by
    ~2 cm per span and tilt the droppers."""
    y = height + (np.zeros_like(node_x) if profile is None else np.asarray(profile, dtype=float))
    z = None if cable.lateral is None else np.asarray(z if z is not None else np.zeros_like(node_x), dtype=float)
    positions, tangents = cable.reference_nodes(node_x, y, z)
    nodes = [cable.add_node(mbs, p, t) for p, t in zip(positions, tangents)]
    handles = WireHandles(name, nodes, [], node_x, height, y, cable, z)
    if not with_elements:  # the tensioned-beam wire: its GenericODE2 comes with the extras
        return handles
    properties = dict(massPerLength=wire.mass_per_length, bendingStiffness=wire.bending_stiffness,
                      axialStiffness=wire.axial_stiffness, bendingDamping=wire.bending_damping,
                      axialDamping=wire.axial_damping,
                      # unstretched length shorter: the wire starts at tension T
                      referenceAxialStrain=-wire.tension / wire.axial_stiffness)
    if reduced_integration:  # Exudyn's reduced Gauss rule of the axial strain (docs/performance.md: sigma 7e-7)
        properties["useReducedOrderIntegration"] = 1
    changed = sections.changed() if sections is not None else np.zeros(len(nodes) - 1, dtype=bool)
    handles.elements.extend(cable.add_element(mbs, [nodes[i], nodes[i + 1]], length,
                                              _section(wire, properties, sections, i) if changed[i] else properties,
                                              cable.wire_visualization)
                            for i, length in enumerate(handles.chords()))
    return handles


def _section(wire: WireModel, properties: dict, sections: WireSections, i: int) -> dict:
    """One element's properties with its defects (wear, a clamp's bending stiffness); the reference
    strain follows EA so that the element still starts at the balance weight's tension."""
    ea = wire.axial_stiffness * sections.axial[i]
    return dict(properties, massPerLength=wire.mass_per_length * sections.mass[i],
                bendingStiffness=wire.bending_stiffness * sections.bending[i] + sections.added_bending[i],
                axialStiffness=ea, axialDamping=wire.axial_damping * sections.axial[i],
                bendingDamping=wire.bending_damping * sections.bending[i],
                referenceAxialStrain=-wire.tension / ea)


def coordinate_marker(mbs, node: int, coordinate: int) -> int:
    return mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=node, coordinate=coordinate))


def add_tensioning(mbs, wire: WireModel, handles: WireHandles, ground_marker: int, mid_node: int) -> None:
    ends = ((handles.nodes[0], -1.0), (handles.nodes[-1], 1.0))
    for (node, sign), kind in zip(ends, wire.tensioning):
        m = coordinate_marker(mbs, node, handles.cable.X)
        if kind == "fixed_anchor":
            mbs.AddObject(eii.CoordinateConstraint(markerNumbers=[ground_marker, m]))
        else:  # balance weight: constant force along the track
            mbs.AddLoad(eii.LoadCoordinate(markerNumber=m, load=sign * wire.tension))
    if wire.tensioning == ("balance_weight", "balance_weight"):
        # weights at both ends: a mid-point anchor fixes the line along the track
        m = coordinate_marker(mbs, mid_node, handles.cable.X)
        mbs.AddObject(eii.CoordinateConstraint(markerNumbers=[ground_marker, m]))


class _NodalExtras:
    """Gravity and lumped masses (clamps, steady arms) of one wire. Gravity on the cable is its
    consistent nodal load, constant because the ANCF mass matrix is; lumped masses are small
    GenericODE2 objects on their node (mass on the position coordinates only)."""

    def __init__(self, wire: WireHandles, wire_model: WireModel, gravity: float, mass_factor: np.ndarray | None = None):
        self.wire = wire
        c = self.cable = wire.cable
        n = len(wire.nodes)
        self.force = np.zeros(c.per_node * n)
        self.mass = np.zeros(n)
        for i, L in enumerate(wire.chords()):
            w = wire_model.mass_per_length * gravity * (1.0 if mass_factor is None else mass_factor[i])
            # cubic Hermite shape functions: y forces wL/2, y-slope moments -/+ wL^2/12
            self.force[c.index(i, c.Y)] -= w * L / 2
            self.force[c.index(i, c.Y_S)] -= w * L ** 2 / 12
            self.force[c.index(i + 1, c.Y)] -= w * L / 2
            self.force[c.index(i + 1, c.Y_S)] += w * L ** 2 / 12
        self.gravity = gravity

    def add_mass(self, node_index: int, mass: float) -> None:
        if mass > 0:
            self.mass[node_index] += mass
            self.force[self.cable.index(node_index, self.cable.Y)] -= mass * self.gravity

    def mass_per_coordinate(self) -> np.ndarray:
        """The lumped masses on every coordinate of the wire (kg): on positions, not on slopes."""
        c = self.cable
        on_position = np.zeros(c.per_node)
        on_position[list(c.positions)] = 1.0
        return np.repeat(self.mass, c.per_node) * np.tile(on_position, len(self.mass))

    def build(self, mbs, tangent: WireTangent | None = None) -> None:
        if tangent is not None:
            # the linearised wire carries its masses and gravity itself: ~10^4 coordinate loads
            # cost more per residual than the wire's sparse matrices
            add_linear_wire(mbs, self.wire.nodes, tangent, self.force, self.mass_per_coordinate())
            return
        hidden = {'show': False, 'color': [-1.0] * 4, 'triangleMesh': [], 'showNodes': False,
                  'graphicsDataUserFunction': 0}
        per_coordinate = self.mass_per_coordinate().reshape(len(self.mass), self.cable.per_node)
        for i in np.nonzero(self.mass)[0]:
            mbs.AddObject(eii.ObjectGenericODE2(nodeNumbers=[self.wire.nodes[i]], massMatrix=np.diag(per_coordinate[i]),
                                                visualization=hidden))
        # gravity as constant coordinate loads: one GenericODE2 over the whole wire would carry a
        # dense local Jacobian (10^8 entries at 0.5 m elements) and make every static solve crawl
        per_node = self.cable.per_node
        for k in np.nonzero(self.force)[0]:
            marker = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=self.wire.nodes[k // per_node],
                                                            coordinate=int(k % per_node)))
            mbs.AddLoad(eii.LoadCoordinate(markerNumber=marker, load=float(self.force[k])))


def nodal_extras(model: CatenaryModel, geo: LineGeometry, form: FormFinding, cw: WireHandles,
                 mw: WireHandles | None) -> tuple[_NodalExtras, _NodalExtras | None]:
    """Gravity and lumped masses (support masses, dropper clamps and half the dropper) per wire."""
    g = model.gravity
    sections = wire_sections(model, geo) if model.defects else None
    cw_extras = _NodalExtras(cw, model.contact_wire, g, None if sections is None else sections.mass)
    for inode in geo.support_nodes:
        cw_extras.add_mass(int(inode), model.steady_arms.mass)
    for inode, mass in point_masses(model, geo):
        cw_extras.add_mass(inode, mass)
    for element, angle in kinks(model, geo):
        # a kink θ is an unstressed curvature θ/L over its element: the end moments ∓EI θ/L on the slopes
        ei = model.contact_wire.bending_stiffness * sections.bending[element] + sections.added_bending[element]
        moment = ei * angle / cw.chords()[element]
        cw_extras.force[cw.cable.index(element, cw.cable.Y_S)] -= moment
        cw_extras.force[cw.cable.index(element + 1, cw.cable.Y_S)] += moment
    if mw is None:
        return cw_extras, None
    mw_extras = _NodalExtras(mw, model.messenger_wire, g)
    d = model.droppers
    for inode in geo.support_nodes:
        mw_extras.add_mass(int(inode), model.messenger_supports.mass)
    for inode, md in zip(geo.dropper_nodes, form.dropper_mass):
        cw_extras.add_mass(int(inode), d.clamp_mass_contact_wire + md / 2)
        mw_extras.add_mass(int(inode), d.clamp_mass_messenger_wire + md / 2)
    return cw_extras, mw_extras


def add_supports(mbs, support: SupportModel, wire: WireHandles, geo: LineGeometry, preloads: np.ndarray,
                 ground_marker: int, stiffness: np.ndarray | None = None) -> list[SupportHandles]:
    """A vertical spring with its preload at every support (``stiffness``: per support, else the model's)."""
    out = []
    ks = np.full(len(preloads), support.stiffness) if stiffness is None else stiffness
    for x, inode, f0, k in zip(geo.support_x, geo.support_nodes, preloads, ks):
        node = wire.nodes[inode]
        m = coordinate_marker(mbs, node, wire.cable.Y)
        spring = mbs.AddObject(eii.ObjectConnectorCoordinateSpringDamper(
            markerNumbers=[ground_marker, m], stiffness=float(k) if stiffness is not None else support.stiffness,
            damping=support.damping,
            visualization=_HIDDEN))
        load = mbs.AddLoad(eii.LoadCoordinate(markerNumber=m, load=float(f0)))
        out.append(SupportHandles(float(x), node, spring, load))
    return out


def add_lateral_holds(mbs, wire: WireHandles, geo: LineGeometry, stiffness: float | None, damping: float,
                      ground_marker: int) -> list[LateralHold]:
    """A lateral spring on the wire's z at every support (the registration arms, the messenger's clamps)."""
    k = stiffness if stiffness is not None else DEFAULT_LATERAL_STIFFNESS
    out = []
    for x, inode in zip(geo.support_x, geo.support_nodes):
        node = wire.nodes[inode]
        m = coordinate_marker(mbs, node, wire.cable.Z)
        # force k q_z: the wire's reference z is the stagger, so the spring is unstressed there
        spring = mbs.AddObject(eii.ObjectConnectorCoordinateSpringDamper(
            markerNumbers=[ground_marker, m], stiffness=float(k), damping=float(damping), visualization=_HIDDEN))
        out.append(LateralHold(float(x), node, spring, float(wire.reference_z[inode])))
    return out


def add_droppers(mbs, model: CatenaryModel, geo: LineGeometry, form: FormFinding, cw: WireHandles, mw: WireHandles,
                 keep: list, symbolic: bool = True, visualization: dict | None = None) -> list[DropperHandles]:
    """Tension-only springs from the messenger to the contact wire at every dropper node."""
    d = model.droppers
    out = []
    for x, inode, span, length, k in zip(geo.dropper_x, geo.dropper_nodes, geo.dropper_span,
                                         form.dropper_lengths, form.dropper_stiffness):
        m_top = mbs.AddMarker(eii.MarkerNodePosition(nodeNumber=mw.nodes[inode]))
        m_bot = mbs.AddMarker(eii.MarkerNodePosition(nodeNumber=cw.nodes[inode]))
        c = mbs.AddObject(eii.ObjectConnectorSpringDamper(
            markerNumbers=[m_top, m_bot], referenceLength=float(length), stiffness=float(k),
            damping=d.damping, springForceUserFunction=dropper_law(mbs, symbolic, keep),
            visualization=visualization or _HIDDEN))
        out.append(DropperHandles(float(x), int(span), c, cw.nodes[inode], mw.nodes[inode]))
    return out


def build_catenary(mbs: exu.MainSystem, model: CatenaryModel, geo: LineGeometry, form: FormFinding,
                   cw_profile: np.ndarray | None = None, mw_profile: np.ndarray | None = None,
                   symbolic_droppers: bool = True, n_probes: int = 1,
                   tangents: dict[str, WireTangent] | None = None, cable: PlanarCable = PLANAR,
                   reduced_integration: bool = False, with_droppers: bool = True) -> CatenaryHandles:
    """Add the catenary to ``mbs`` (not assembled); wires are laid on the given profiles (m, from support level).

    ``cable``: the wires' element (:data:`~pantocat.catenary.cable2d.PLANAR`, or
    :data:`~pantocat.catenary.cable3d.SPATIAL`: then the wires lie on their stagger and registration
    arms and messenger clamps hold them laterally; ``form.dropper_lengths`` are then the inclined
    lengths, :func:`~pantocat.catenary.lateral.inclined_form`). ``tangents`` (wire name ->
    :class:`WireTangent`) builds the linearised wire model instead of cable elements; such a
    catenary has no elements, so it takes no probes. ``reduced_integration``: the cable elements
    with Exudyn's reduced-order Gauss rule (``useReducedOrderIntegration = 1``; the dynamics use it,
    the statics keep the full rule). ``with_droppers=False`` leaves the droppers out, for
    :func:`add_catenary_droppers` to add after everything else (a system stepped on threads)."""
    tangents = tangents or {}
    mbs.AddObject(eii.ObjectGround())
    gnode = mbs.AddNode(eii.NodePointGround())
    gmarker = coordinate_marker(mbs, gnode, 0)
    mid_node = int(geo.support_nodes[len(geo.support_nodes) // 2])
    lateral = cable.lateral is not None
    installed = replace(model, lateral=lateral_with_errors(model)) if model.defects else model

    cw = _build_wire(mbs, "contact_wire", model.contact_wire, geo.node_x, 0.0, cw_profile, cable,
                     lateral_layout(installed, geo, "contact_wire") if lateral else None, "contact_wire" not in tangents,
                     wire_sections(model, geo) if model.defects else None, reduced_integration)
    add_tensioning(mbs, model.contact_wire, cw, gmarker, cw.nodes[mid_node])
    steady = add_supports(mbs, model.steady_arms, cw, geo, form.steady_arm_preloads, gmarker,
                          steady_arm_stiffness(model) if model.defects else None)
    sa = model.steady_arms
    arms = add_lateral_holds(mbs, cw, geo, sa.lateral_stiffness, sa.damping, gmarker) if lateral else []

    mw, msup, mholds, droppers, keep = None, [], [], [], []
    if model.has_messenger:
        mw = _build_wire(mbs, "messenger_wire", model.messenger_wire, geo.node_x, model.encumbrance, mw_profile,
                         cable, lateral_layout(model, geo, "messenger_wire") if lateral else None,
                         "messenger_wire" not in tangents, reduced_integration=reduced_integration)
        add_tensioning(mbs, model.messenger_wire, mw, gmarker, mw.nodes[mid_node])
        ms = model.messenger_supports
        msup = add_supports(mbs, ms, mw, geo, form.messenger_support_preloads, gmarker)
        mholds = add_lateral_holds(mbs, mw, geo, ms.lateral_stiffness, ms.damping, gmarker) if lateral else []
        if with_droppers:
            droppers = add_droppers(mbs, model, geo, form, cw, mw, keep, symbolic_droppers, cable.dropper_visualization)
    if lateral:
        draw_poles(mbs, model, geo)

    cw_extras, mw_extras = nodal_extras(model, geo, form, cw, mw)
    if mw_extras is not None:
        mw_extras.build(mbs, tangents.get("messenger_wire"))
    cw_extras.build(mbs, tangents.get("contact_wire"))
    # point loads that static work (elasticity, pantograph preload) moves along the CW
    probe_markers = [mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=cw.elements[0], localPosition=[0.0, 0.0, 0.0]))
                     for _ in range(n_probes)]
    probe_loads = [mbs.AddLoad(eii.LoadForceVector(markerNumber=m, loadVector=[0.0, 0.0, 0.0])) for m in probe_markers]
    return CatenaryHandles(model, geo, cw, mw, droppers, steady, msup, probe_markers, probe_loads, gmarker, keep,
                           registration_arms=arms, messenger_holds=mholds)


def add_catenary_droppers(mbs: exu.MainSystem, cat: CatenaryHandles, form: FormFinding) -> None:
    """The droppers of a catenary built with ``with_droppers=False``, added now. Why later: Exudyn
    1.13's threaded residual (``parallel.numberOfThreads > 1``) evaluates the first N items of its
    list of all bodies and connectors, N the number of those WITHOUT a user function, and then the
    user-function ones again serially; correct only when every item with a user function (the
    droppers' symbolic law) comes after every item without (docs/performance.md)."""
    if cat.messenger_wire is None:
        return
    cat.droppers.extend(add_droppers(mbs, cat.model, cat.geometry, form, cat.contact_wire, cat.messenger_wire,
                                     cat.keep_alive, visualization=cat.contact_wire.cable.dropper_visualization))


def _tension_only_python(mbs, t, itemNumber, deltaL, deltaL_t, stiffness, damping, force):
    return stiffness * deltaL + damping * deltaL_t if deltaL > 0 else 0.0
