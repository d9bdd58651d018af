"""A pantograph under a railway switch: the turnout wire (a pre-tensioned 3D ANCF cable between two
fixed anchors) coming in from the side over a rigid main wire that holds the bow at its static
force; every wire with every strip and horn (``contact/switch.py``), several contacts at once.

The frame: x along the track, y up from the strip's static top under the main wire, z lateral from
the bow's centre line. The turnout wire lies on its chord (``SwitchLine.turnout_at``) at its tension:
its weight is carried by its own droppers and messenger, which are not modelled (a taut wire
between two anchors alone would sag m g L^2 / (8 T), 6 cm over 24 m at 12 kN, below the chord
whatever its stress-free shape); its mass and inertia are kept. So the start is static as built
(the wire straight at its tension, the lumped chain in equilibrium on the main wire at its static
force, the bow beyond the turnout wire's reach); one generalized-alpha run at the study's step
follows, recording every contact each step.
"""
from __future__ import annotations

import dataclasses
import math
import time as _time
from dataclasses import dataclass, field

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from ..catenary.cable3d import SPATIAL
from ..config.simulation import SolverSettings
from ..config.switch import SwitchStudy
from ..errors import SolverError
from ..contact.switch import (BodyFrame, CableContact, CableWire, RigidWireContact, StripFrame, add_body_load,
                              add_strip_load, head_surfaces, horn_tubes)
from ..contact.tube import Tube
from ..pantograph import build_pantograph, kind_of
from ..pantograph.horns import bind as bind_horns, horn_anchor
from .monolithic import dynamic_settings


@dataclass
class SwitchSystem:
    """The built system and what the run reads."""

    sc: exu.SystemContainer
    mbs: exu.MainSystem
    wire: CableWire
    contacts: list             # CableContact (turnout) and RigidWireContact (main wire)
    frames: list[StripFrame]
    main_height: float         # m, centre of the rigid main wire
    keep: list = field(default_factory=list)
    pantograph: object = None  # PantographHandles: its per-step hooks (a multibody's pressure control)


def turnout_wire(mbs, study: SwitchStudy, origin: tuple[float, float, float]) -> CableWire:
    """The turnout wire on its chord at its tension between two fixed anchors; ``origin``: where its
    chord's frame lies in the run's (x of its first anchor, height and lateral position of the main
    wire it is measured from)."""
    line, w = study.line, study.line.turnout_wire
    n = max(2, int(math.ceil(line.line_length / line.element_length)))
    xs = np.linspace(0.0, line.line_length, n + 1)
    pts = np.array([[origin[0] + x, origin[1] + line.turnout_at(x)[0], origin[2] + line.turnout_at(x)[1]] for x in xs])
    tang = np.gradient(pts, axis=0)
    tang /= np.linalg.norm(tang, axis=1)[:, None]
    nodes = [SPATIAL.add_node(mbs, p, t) for p, t in zip(pts, tang)]
    props = dict(massPerLength=w.mass_per_length, bendingStiffness=w.bending_stiffness, axialStiffness=w.axial_stiffness,
                 bendingDamping=w.bending_damping, axialDamping=w.axial_damping,
                 referenceAxialStrain=-w.tension / w.axial_stiffness)  # starts at tension T
    lengths = [float(np.linalg.norm(pts[i + 1] - pts[i])) for i in range(n)]
    elements = [SPATIAL.add_element(mbs, [nodes[i], nodes[i + 1]], lengths[i], props, SPATIAL.wire_visualization)
                for i in range(n)]
    ground = mbs.AddNode(eii.NodePointGround())
    gm = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=ground, coordinate=0))
    for node in (nodes[0], nodes[-1]):  # fixed anchors: position held, slope free
        for k in range(3):
            m = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=node, coordinate=k))
            mbs.AddObject(eii.CoordinateConstraint(markerNumbers=[gm, m]))
    return CableWire(elements, nodes, lengths, study.line.wire_radius)


def _pantograph(mbs, study: SwitchStudy, keep: list):
    """The pantograph on the main wire at its static force: the lumped chain at its static uplift, a
    multibody linkage at its nominal working height (the rail below so that the strips are at y = 0)
    with the cam designed for that uplift at the set-point pressure."""
    pan = study.pantograph
    model = dataclasses.replace(pan, static_uplift=study.line.main_wire.static_force - pan.aerodynamic_force(study.speed))
    rail = -(model.roof_height + model.nominal_working_height) if kind_of(pan).linkage else 0.0
    return model, build_pantograph(mbs, model, name="pantograph", x0=study.start, speed=study.speed, head_height=0.0,
                                   keep=keep, rail_level=rail, dimensions=3)


def strip_contacts(mbs, study: SwitchStudy, wire: CableWire, handles, main_height: float | None,
                   with_horns: bool) -> tuple[list, list[StripFrame]]:
    """Per strip: its capsule (and, on a lumped head, its horns) against the turnout wire and the
    rigid main wire (``main_height`` None: the main wire is a catenary's, in contact of its own)."""
    pan, line = study.pantograph, study.line
    contacts, frames = [], []
    for strip_model, strip in zip(pan.strips, handles.strips):
        frame = StripFrame(study.start + strip.x_offset, study.speed, strip)
        surfaces = head_surfaces(strip_model.length, study.strip_end_radius, study.strip_contact,
                                 pan.horn_profile if with_horns else None)
        mine = [CableContact(mbs, wire, s, frame, f"turnout/{strip.name}/{s.name}") for s in surfaces]
        if main_height is not None:
            mine.append(RigidWireContact(main_height, line.main_wire.lateral_position, line.wire_radius, surfaces[0],
                                         frame, f"main/{strip.name}/strip"))
        add_strip_load(mbs, strip.marker, mine)
        contacts.extend(mine)
        frames.append(frame)
    return contacts, frames


def _bow_horns(mbs, study: SwitchStudy, wire: CableWire, model, handles):
    """A multibody bow's horns: tubes on an anchor of the bow (``pantograph/horns.py``), their
    reaction on the bow. The surfaces are set after ``Assemble`` (:func:`_bind_horns`)."""
    anchor = horn_anchor(mbs, model, handles.built)
    frame = BodyFrame(study.speed, anchor)
    law, r = model.horn_profile.contact, model.horn_profile.tube_radius
    horns = [CableContact(mbs, wire, Tube(n, (), r, law), frame, f"turnout/{model.head_body}/{n}") for n in anchor.drawing]
    add_body_load(mbs, frame, horns)
    return horns, frame


def build(study: SwitchStudy) -> SwitchSystem:
    """The switch, the pantograph and all contacts in one Exudyn system."""
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    keep: list = []
    model, handles = _pantograph(mbs, study, keep)
    linkage = kind_of(model).linkage
    # the rigid main wire sinks each strip's share / k into it at rest: the bow starts in equilibrium
    share = study.line.main_wire.static_force / len(handles.strips)
    main_height = study.line.wire_radius - share / study.strip_contact.stiffness
    wire = turnout_wire(mbs, study, (0.0, main_height, 0.0))
    contacts, frames = strip_contacts(mbs, study, wire, handles, main_height, with_horns=not linkage)
    horns = _bow_horns(mbs, study, wire, model, handles) if linkage else None
    mbs.Assemble()
    wire.bind(mbs)
    if horns is not None:
        bind_horns(mbs, horns[1].anchor, model, handles.built)
        tubes = {t.name: t for t in horn_tubes(horns[1].anchor, model.horn_profile)}
        for c in horns[0]:
            c.surface = tubes[c.surface.name]
        contacts.extend(horns[0])
    return SwitchSystem(sc, mbs, wire, contacts, frames, main_height, keep, handles)


def run(study: SwitchStudy, record) -> dict:
    """Build and run the pass; ``record(system, t)`` is called at the start
    of every step (after the contacts are placed). Returns wall times and step counts."""
    t0 = _time.perf_counter()
    system = build(study)  # already static: the wire on its chord at its tension, the bow on the main wire
    t1 = _time.perf_counter()
    duration = (study.end - study.start) / study.speed

    hooks = list(system.pantograph.pre_step)
    reached = [0.0]   # the last step's time, for a divergence report

    def pre_step(mbs, t):
        for hook in hooks:
            hook(mbs, t)
        for c in system.contacts:
            c.place(mbs, t)
        record(system, t)
        reached[0] = t
        return True

    system.mbs.SetPreStepUserFunction(pre_step)
    solver = SolverSettings(time_step=study.time_step, newton_tolerance=1e-5)  # its recorded setting
    ss = dynamic_settings(solver, duration)
    ss.solution.sensors.writePeriod = duration
    try:
        system.mbs.SolveDynamic(ss, solverType=exu.DynamicSolverType.GeneralizedAlpha)
    except exu.SolverError:   # Exudyn's Newton gave up (step reductions exhausted): say when and where
        t = reached[0]
        raise SolverError(f"{study.name}: the dynamic solve failed at t = {t:.4f} s, bow at x = "
                          f"{study.start + study.speed * t:.3f} m") from None
    t2 = _time.perf_counter()
    return {"build_s": t1 - t0, "dynamics_s": t2 - t1, "steps": int(round(duration / study.time_step)),
            "elements": len(system.wire.elements)}


# Cost of a pass, measured on the shared 2-core machine at a light load (docs/railway-switch.md,
# "Cost"): the 0.125 m turnout wire (192 elements) dominates, ~12 ms a 0.5 ms step with the lumped
# and the rigid multibody pantograph alike. A flexible body adds its reduced-order body: the
# partially flexible pantograph (4 flexible bodies) took 1.5x the rigid one's time on the same
# map case (the ratio; the machine's load then made both ~10x slower than these constants).
S_PER_ELEMENT_STEP = 6.4e-5
S_PER_FLEXIBLE_BODY_STEP = 1.5e-3
BUILD_S = 3.0


def estimate_time_s(study: SwitchStudy) -> float:
    """Wall time (s) of one pass: build plus steps x (wire elements + flexible bodies)."""
    steps = (study.end - study.start) / study.speed / study.time_step
    elements = max(2, math.ceil(study.line.line_length / study.line.element_length))
    flexible = sum(1 for b in getattr(study.pantograph, "bodies", ()) if getattr(b, "flexible", None) is not None)
    return BUILD_S + steps * (elements * S_PER_ELEMENT_STEP + flexible * S_PER_FLEXIBLE_BODY_STEP)
