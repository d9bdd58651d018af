"""Multibody pantograph: rigid linkage bodies, pin joints and bushings, two strips on their own
head suspensions, the pneumatic piston acting on the lower arm through the cam, the base damper,
the aerodynamic uplift on the bow and an optional car-body motion at the base.

Bodies are built by one function per body kind from the body record (``_BODY_BUILDERS``); joints,
springs and loads find bodies by name and ask them for markers at drawing-pose points, so a
flexible (Craig-Bampton) body is one more builder later. (The actuated lower arm's rotation
coordinate and the strips are rigid by design.)
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np
from exudyn.utilities import CreateSymbolicUserFunction

from ..config.multibody import BodyModel, MultibodyPantograph
from ..errors import PantocatError, SolverError
from .base import PantographHandles, StripHandles
from .cam import CamProfile, design_cam
from .control import PressureController
from .head_suspension import add_head_suspension
from .linkage import GRAVITY, Linkage

esym = exu.symbolic
_HIDDEN = {'show': False, 'drawSize': -1.0, 'color': [-1.0] * 4}


@dataclass
class Layout:
    """Where the linkage sits: the kinematic pose for the requested strip height, in absolute
    coordinates (m), and the static forces it was designed for."""

    model: MultibodyPantograph
    pose_q: np.ndarray          # (x, y, phi) per body, absolute
    phi: float                  # lower-arm rotation from the drawing pose, rad
    shift: np.ndarray           # drawing (roof datum) -> absolute: add this to points
    head_height: float          # m, strip contact surfaces
    pressure: float             # Pa, piston pressure for the static state
    contact_force: float        # N total, virtual-work estimate at this height and pressure (+ aero)
    aero: float                 # N on the bow
    cam: CamProfile


@dataclass
class Built:
    """Items created by :func:`_add_pantograph` (private: the public record is PantographHandles)."""

    nodes: list[int] = field(default_factory=list)           # every node, in creation order
    body_nodes: dict[str, int] = field(default_factory=dict)
    bodies: dict[str, int] = field(default_factory=dict)
    strip_nodes: list[int] = field(default_factory=list)
    strip_markers: list[int] = field(default_factory=list)   # MarkerNodeCoordinate, vertical
    ground_coordinate: int = -1
    piston: int = -1
    aero_load: int = -1
    sensor_arm: int = -1
    bushings: list[int] = field(default_factory=list)       # CartesianSpringDamper per bushing joint
    suspensions: list[tuple[int, float]] = field(default_factory=list)  # (SpringDamper, preload N) per strip
    heads: list = field(default_factory=list)                           # head_suspension.HeadItems per strip


def plan_layout(model: MultibodyPantograph, *, x0: float, speed: float, head_height: float,
                rail_level: float = 0.0) -> Layout:
    """Solve the working configuration for strips at ``head_height`` (m, system frame); the rail
    is at ``rail_level`` in that frame, the roof datum ``model.roof_height`` above the rail."""
    link = Linkage(model)
    roof = rail_level + model.roof_height
    h = head_height - roof
    lo, hi = model.actuation.working_range
    if not lo - 1e-9 <= h <= hi + 1e-9:
        raise PantocatError(f"{model.file}: strips at y = {head_height:.3f} m are {h:.3f} m above the roof "
                            f"datum (rail at y = {rail_level:g} m, roof {model.roof_height:g} m above it), "
                            f"outside the working range {lo:.2f}-{hi:.2f} m")
    phi = link.phi_at_height(h)
    pose = link.pose(phi)
    centre = np.mean([link.body_point(pose.q, model.head_body, link.points[s.base_point])
                      for s in model.strip_bodies], axis=0)
    shift = np.array([x0 - centre[0], roof])
    q = pose.q.copy()
    q[:, :2] += shift
    pressure = model.control.setpoint(speed)
    cam = design_cam(model)
    aero = model.aerodynamic_force(speed)
    force = link.contact_force_for_torque(phi, pressure * model.actuation.piston_area * cam.lever(phi)) + aero
    return Layout(model, q, phi, shift, head_height, pressure, force, aero, cam)


# -- force laws (symbolic: compiled, evaluated in the Newton loop at no Python cost) -------------
def _piston_law(cam: CamProfile, phi_ref: float):
    """Cam torque on the lower-arm rotation: -F_piston * r(phi); F_piston is the connector's
    ``stiffness`` parameter, which the controller sets each step."""
    def law(mbs, t, itemNumber, displacement, velocity, stiffness, damping, offset):
        phi = esym.Real(phi_ref) + displacement
        phi = esym.IfThenElse(phi < esym.Real(cam.phi_lo), esym.Real(cam.phi_lo), phi)
        phi = esym.IfThenElse(phi > esym.Real(cam.phi_hi), esym.Real(cam.phi_hi), phi)
        x = phi - esym.Real(cam.phi_mid)
        lever = esym.Real(cam.coefficients[0])
        for coeff in cam.coefficients[1:]:
            lever = lever * x + esym.Real(coeff)
        return -stiffness * lever

    return law


def _damper_law(raising: float, lowering: float):
    def law(mbs, t, itemNumber, displacement, velocity, stiffness, damping, offset):
        return esym.IfThenElse(velocity > esym.Real(0), esym.Real(raising) * velocity, esym.Real(lowering) * velocity)

    return law


def _base_motion(amplitude: float, frequency: float):
    def offset(mbs, t, itemNumber, lOffset):
        return esym.Real(amplitude) * esym.sin(esym.Real(2 * np.pi * frequency) * t)

    return offset


# -- bodies ---------------------------------------------------------------------------------
@dataclass
class BodyItems:
    """What a body builder created. Joints, springs and loads only use ``marker``, so a flexible
    (Craig-Bampton) body is one more builder returning super-element markers."""

    node: int                 # the body's reference node
    obj: int
    nodes: list[int]          # every node it created, in order (initial coordinates follow it)
    marker: Callable[[np.ndarray, bool], int]   # (point in the drawing pose, with orientation?) -> marker


def _rigid_body(mbs: exu.MainSystem, body: BodyModel, ref: np.ndarray, init: Callable[[int], np.ndarray],
                graphics: list) -> BodyItems:
    node = mbs.AddNode(eii.NodeRigidBody2D(referenceCoordinates=[float(v) for v in ref],
                                           initialCoordinates=[float(v) for v in init(3)],
                                           initialVelocities=[0.0, 0.0, 0.0]))
    obj = mbs.AddObject(eii.ObjectRigidBody2D(nodeNumber=node, mass=body.mass, inertia=body.inertia,
                                              visualization=eii.VObjectRigidBody2D(graphicsData=graphics)))
    mbs.AddLoad(eii.LoadMassProportional(markerNumber=mbs.AddMarker(eii.MarkerBodyMass(bodyNumber=obj)),
                                         loadVector=[0.0, -GRAVITY, 0.0]))
    return BodyItems(node, obj, [node], _rigid_markers(mbs, obj, np.array(body.centre_of_mass)))


def _rigid_markers(mbs: exu.MainSystem, obj: int, c0: np.ndarray) -> Callable[[np.ndarray, bool], int]:
    def marker(p_draw: np.ndarray, rigid: bool = False) -> int:
        local = [float(v) for v in (np.asarray(p_draw, float) - c0)] + [0.0]
        cls = eii.MarkerBodyRigid if rigid else eii.MarkerBodyPosition
        return mbs.AddMarker(cls(bodyNumber=obj, localPosition=local))
    return marker


def _body_graphics(model: MultibodyPantograph, body: str, c0: np.ndarray) -> list:
    """Viewer drawing of a body in its own frame: a line through its joints (the bow also through
    its strip seats, plus the horns)."""
    pts = model.point_map
    seq = [pts[j.point] for j in model.joints if body in j.bodies]
    if body == model.head_body:
        seq += [pts[s.base_point] for s in model.strip_bodies]
        seq.sort(key=lambda p: p[0])
    lines = [[(p[0], p[1], 0.0) for p in seq]] if len(seq) > 1 else []
    if body == model.head_body:
        lines += [list(horn) for horn in model.horns]   # horns are lateral (z): drawn in 3D
    colour = exu.graphics.color.steelblue if body != model.head_body else exu.graphics.color.orange
    return [exu.graphics.Lines([[float(p[0] - c0[0]), float(p[1] - c0[1]), float(p[2])] for p in line], color=colour)
            for line in lines]


_BODY_BUILDERS = {"rigid": _rigid_body}


def _add_pantograph(mbs: exu.MainSystem, layout: Layout, keep: list, initial: list | None,
                    quasi_static: bool = False) -> Built:
    """Add every item; ``initial`` are node coordinates (displacements) in creation order;
    ``quasi_static``: pneumatic head suspensions at their supply pressure (a static solve)."""
    m = layout.model
    link = Linkage(m)
    pts = link.points
    out = Built()
    init_iter = iter(initial) if initial is not None else None

    def init(n: int) -> np.ndarray:
        return np.asarray(next(init_iter), float) if init_iter is not None else np.zeros(n)

    gnode = mbs.AddNode(eii.NodePointGround(visualization=_HIDDEN))
    out.ground_coordinate = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=gnode, coordinate=0))

    # base frame: a body held to the roof on x, y, rotation; y may follow the car body
    base_ref = np.array([layout.shift[0], layout.shift[1], 0.0])
    base_node = mbs.AddNode(eii.NodeRigidBody2D(referenceCoordinates=list(base_ref), initialCoordinates=list(init(3)),
                                                initialVelocities=[0.0, 0.0, 0.0]))
    out.nodes.append(base_node)
    base_obj = mbs.AddObject(eii.ObjectRigidBody2D(nodeNumber=base_node, mass=1.0, inertia=1.0))
    exc = m.excitation
    for coord in range(3):
        mk = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=base_node, coordinate=coord))
        ufun = 0
        if coord == 1 and exc.active:
            ufun = CreateSymbolicUserFunction(mbs, _base_motion(exc.amplitude, exc.frequency), 'offsetUserFunction',
                                              itemTypeName='ObjectConnectorCoordinate')
            keep.append(ufun)
        mbs.AddObject(eii.ObjectConnectorCoordinate(markerNumbers=[out.ground_coordinate, mk], offsetUserFunction=ufun,
                                                    visualization=_HIDDEN))
    out.body_nodes[m.base_name] = base_node
    out.bodies[m.base_name] = base_obj
    items = {m.base_name: BodyItems(base_node, base_obj, [base_node], _rigid_markers(mbs, base_obj, np.zeros(2)))}

    for i, b in enumerate(m.bodies):
        body = _BODY_BUILDERS[b.kind](mbs, b, layout.pose_q[i], init,
                                      _body_graphics(m, b.name, np.array(b.centre_of_mass)))
        items[b.name] = body
        out.nodes.extend(body.nodes)
        out.body_nodes[b.name] = body.node
        out.bodies[b.name] = body.obj

    def body_marker(body: str, p_draw: np.ndarray, rigid: bool = False) -> int:
        return items[body].marker(p_draw, rigid)

    for j in m.joints:
        mk = [body_marker(b, pts[j.point]) for b in j.bodies]
        if j.type == "revolute":
            mbs.AddObject(eii.ObjectJointRevolute2D(markerNumbers=mk, visualization=_HIDDEN))
        else:  # bushing: a stiff radial spring-damper where real pantographs have rubber eyes
            out.bushings.append(mbs.AddObject(eii.ObjectConnectorCartesianSpringDamper(
                markerNumbers=mk, stiffness=[j.stiffness, j.stiffness, 0.0], damping=[j.damping, j.damping, 0.0],
                visualization=_HIDDEN)))

    # lower arm: piston torque through the cam, and the base damper, on its rotation coordinate
    arm = out.body_nodes[m.actuation.body]
    arm_rot = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=arm, coordinate=2))
    piston_fn = CreateSymbolicUserFunction(mbs, _piston_law(layout.cam, layout.phi), 'springForceUserFunction',
                                           itemTypeName='ObjectConnectorCoordinateSpringDamper')
    damper_fn = CreateSymbolicUserFunction(mbs, _damper_law(m.actuation.damper_raising, m.actuation.damper_lowering),
                                           'springForceUserFunction', itemTypeName='ObjectConnectorCoordinateSpringDamper')
    keep.extend([piston_fn, damper_fn])
    out.piston = mbs.AddObject(eii.ObjectConnectorCoordinateSpringDamper(
        markerNumbers=[out.ground_coordinate, arm_rot], stiffness=layout.pressure * m.actuation.piston_area,
        springForceUserFunction=piston_fn, visualization=_HIDDEN))
    mbs.AddObject(eii.ObjectConnectorCoordinateSpringDamper(
        markerNumbers=[out.ground_coordinate, arm_rot], springForceUserFunction=damper_fn, visualization=_HIDDEN))
    out.sensor_arm = mbs.AddSensor(eii.SensorNode(nodeNumber=arm, outputVariableType=exu.OutputVariableType.Coordinates,
                                                  storeInternal=True, writeToFile=False))

    # strips: rigid bodies sliding on the bow's vertical axis, each on its own spring box
    head_i = [b.name for b in m.bodies].index(m.head_body)
    bow_rot = float(layout.pose_q[head_i, 2])
    n_strips = len(m.strip_bodies)
    rot = np.array([[np.cos(bow_rot), -np.sin(bow_rot)], [np.sin(bow_rot), np.cos(bow_rot)]])
    axis = rot @ np.array([0.0, 1.0])
    for s in m.strip_bodies:
        base_pt = link.body_point(layout.pose_q - np.r_[layout.shift, 0.0], m.head_body, pts[s.base_point]) + layout.shift
        along = (layout.head_height - base_pt[1]) / axis[1]
        pos = base_pt + along * axis
        node = mbs.AddNode(eii.NodeRigidBody2D(referenceCoordinates=[float(pos[0]), float(pos[1]), bow_rot],
                                               initialCoordinates=list(init(3)), initialVelocities=[0.0, 0.0, 0.0]))
        out.nodes.append(node)
        strip_drawing = [exu.graphics.Brick(centerPoint=[0.0, -0.01, 0.0], size=[0.06, 0.02, 0.05],
                                            color=exu.graphics.color.grey)]
        obj = mbs.AddObject(eii.ObjectRigidBody2D(nodeNumber=node, mass=s.mass, inertia=s.inertia,
                                                  visualization=eii.VObjectRigidBody2D(graphicsData=strip_drawing)))
        mbs.AddLoad(eii.LoadMassProportional(markerNumber=mbs.AddMarker(eii.MarkerBodyMass(bodyNumber=obj)),
                                             loadVector=[0.0, -GRAVITY, 0.0]))
        on_bow = body_marker(m.head_body, pts[s.base_point], rigid=True)
        on_strip = mbs.AddMarker(eii.MarkerBodyRigid(bodyNumber=obj, localPosition=[0.0, 0.0, 0.0]))
        mbs.AddObject(eii.ObjectJointPrismatic2D(markerNumbers=[on_bow, on_strip], axisMarker0=[0.0, 1.0, 0.0],
                                                 normalMarker1=[1.0, 0.0, 0.0], visualization=_HIDDEN))
        # preload: the spring box carries its share of the contact force and the strip weight
        preload = layout.contact_force / n_strips + s.mass * GRAVITY
        con = {}

        def relative(mbs_, con=con, along=float(along)):
            """Stroke of the strip on its slide (deltaL) and its rate, from the connector's output."""
            d = np.asarray(mbs_.GetObjectOutput(con["i"], exu.OutputVariableType.Displacement))
            v = np.asarray(mbs_.GetObjectOutput(con["i"], exu.OutputVariableType.Velocity))
            dist = float(np.linalg.norm(d))
            return dist - along, float(d @ v) / dist

        head = add_head_suspension(
            mbs, s.suspension, (body_marker(m.head_body, pts[s.base_point]),
                                mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=obj, localPosition=[0.0, 0.0, 0.0]))),
            relative=relative, static_force=preload, keep=keep, kind="spring", reference_length=float(along),
            quasi_static=quasi_static)
        con["i"] = head.connector
        out.suspensions.append((head.connector, preload))
        out.heads.append(head)
        out.strip_nodes.append(node)
        out.strip_markers.append(mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=node, coordinate=1)))

    # aerodynamic uplift on the bow, at the centre of the strips
    centre = np.mean([pts[s.base_point] for s in m.strip_bodies], axis=0)
    out.aero_load = mbs.AddLoad(eii.LoadForceVector(markerNumber=body_marker(m.head_body, centre),
                                                    loadVector=[0.0, layout.aero, 0.0]))
    return out


# -- statics --------------------------------------------------------------------------------
@dataclass
class StaticState:
    coordinates: list[np.ndarray]   # per node of Built.nodes: displacement from the reference
    strip_forces: list[float]       # N, contact force of each strip (pushing the wire up +)


def static_settings() -> exu.SimulationSettings:
    ss = exu.SimulationSettings()
    ss.solution.file.write = False
    ss.solution.sensors.writeHeader = False
    ss.staticSolver.verboseMode = 0
    ss.show.computationTime = False
    ss.show.statistics = False
    ss.staticSolver.newton.relativeTolerance = 1e-10
    ss.staticSolver.newton.absoluteTolerance = 1e-8
    return ss


def solve_static_state(layout: Layout) -> StaticState:
    """Hold the strips at the head height in a private system and solve statics: gives the exact
    equilibrium (bushing deflections, spring-box strokes) and the static contact force per strip."""
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    keep: list = []
    built = _add_pantograph(mbs, layout, keep, None, quasi_static=True)
    holds = [mbs.AddObject(eii.ObjectConnectorCoordinate(markerNumbers=[built.ground_coordinate, mk],
                                                         visualization=_HIDDEN)) for mk in built.strip_markers]
    mbs.Assemble()
    ss = static_settings()
    ok = mbs.SolveStatic(ss)
    residual = mbs.sys['staticSolver'].conv.residual if hasattr(mbs.sys['staticSolver'], 'conv') else 0.0
    if not ok:
        raise SolverError(f"static equilibrium of {layout.model.name} at {layout.head_height:.3f} m failed "
                          f"(residual {residual:.3g})")
    coords = [np.array(mbs.GetNodeOutput(n, exu.OutputVariableType.Coordinates)) for n in built.nodes]
    # after a *static* solve a CoordinateConstraint's Force output is the force it applies to the
    # strip (up +); the strip pushes the wire with the opposite (after a dynamic solve the sign flips)
    forces = [-float(mbs.GetObjectOutput(h, exu.OutputVariableType.Force)) for h in holds]
    return StaticState(coords, forces)


# -- the builder ----------------------------------------------------------------------------
def build_multibody(mbs: exu.MainSystem, model: MultibodyPantograph, *, name: str, x0: float, speed: float,
                    head_height: float, keep: list, rail_level: float = 0.0) -> PantographHandles:
    """Add the multibody pantograph to ``mbs`` in static equilibrium with its strips at
    ``head_height`` (m) and the pressure at the set-point for ``speed`` (m/s). The linkage's working
    height is ``head_height - rail_level - model.roof_height``: pass ``rail_level`` (y of the rail
    in the system frame) when the frame's origin is not the rail, e.g. -5.3 m for a contact wire
    at y = 0 that hangs 5.3 m above the rail.

    Each strip is a rigid body whose node coordinate 1 is its vertical displacement; the contact
    force goes on ``StripHandles.marker`` (a LoadCoordinate). ``handles.pre_step`` holds the
    pressure controller: call it once per step (or :func:`install_pre_step` for a plain run)."""
    layout = plan_layout(model, x0=x0, speed=speed, head_height=head_height, rail_level=rail_level)
    static = solve_static_state(layout)
    built = _add_pantograph(mbs, layout, keep, static.coordinates)

    strips = []
    for s_model, s_body, node, marker in zip(model.strips, model.strip_bodies, built.strip_nodes, built.strip_markers):
        ref_y = float(mbs.GetNodeParameter(node, 'referenceCoordinates')[1])
        strips.append(StripHandles(s_model.name, s_model.x_offset, node, 1, marker, ref_y))

    controller = PressureController(model.control, model.actuation.piston_area, speed, pressure=layout.pressure,
                                    stroke=layout.cam.stroke(layout.phi))
    cam, phi_ref = layout.cam, layout.phi
    sensor, piston, aero_load = built.sensor_arm, built.piston, built.aero_load

    def arm_rotation(mbs_: exu.MainSystem) -> float:
        return phi_ref + float(mbs_.GetSensorValues(sensor)[2])

    def pressure_control(mbs_: exu.MainSystem, t: float) -> None:
        force = controller.step(t, cam.stroke(arm_rotation(mbs_)))
        mbs_.SetObjectParameter(piston, 'stiffness', force)

    def set_speed(mbs_: exu.MainSystem, speed_m_s: float) -> None:
        """Change the train speed: new pressure set-point and aerodynamic force."""
        controller.speed = speed_m_s
        mbs_.SetLoadParameter(aero_load, 'loadVector', [0.0, model.aerodynamic_force(speed_m_s), 0.0])

    signals = {
        "pressure": lambda mbs_: controller.pressure,
        "pressure_setpoint": lambda mbs_: controller.setpoint(),
        "valve_command": lambda mbs_: controller.command,
        "piston_force": lambda mbs_: controller.force,
        "piston_stroke": lambda mbs_: cam.stroke(arm_rotation(mbs_)),
        "lower_arm_rotation": arm_rotation,
    }
    for s_model, head in zip(model.strips, built.heads):
        signals[f"{s_model.name}_head_stroke_m"] = head.stroke
    return PantographHandles(
        name=name, x0=x0, strips=strips, mean_force=float(sum(static.strip_forces)), nodes=list(built.nodes),
        pre_step=[pressure_control], signals=signals,
        extra={"controller": controller, "set_speed": set_speed, "layout": layout, "built": built,
               "static_strip_forces": static.strip_forces})


def install_pre_step(mbs: exu.MainSystem, handles: list[PantographHandles]) -> None:
    """For a plain ``mbs.SolveDynamic`` run: one PreStepUserFunction calling every pantograph hook."""
    hooks = [h for p in handles for h in p.pre_step]

    def pre_step(mbs_: exu.MainSystem, t: float) -> bool:
        for hook in hooks:
            hook(mbs_, t)
        return True

    mbs.SetPreStepUserFunction(pre_step)
