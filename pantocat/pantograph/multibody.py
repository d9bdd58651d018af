"""Multibody pantograph: rigid linkage bodies, pin joints and bushings, two strips on their own
head suspensions, the pneumatic piston acting on the lower arm through the cam, the base damper,
the aerodynamic uplift on the bow and an optional car-body motion at the base.

Bodies are built by one function per body kind from the body record (``_BODY_BUILDERS``); joints,
springs and loads find bodies by name and ask them for markers at drawing-pose points, so a
flexible (Craig-Bampton) body is one more builder later. (The actuated lower arm's rotation
coordinate and the strips are rigid by design.)
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from functools import lru_cache
from types import ModuleType
from typing import Callable

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np
from exudyn.utilities import CreateSymbolicUserFunction

from ..config.multibody import BodyModel, MultibodyPantograph, refuse_flexible_in_2d
from ..errors import ConfigError, Problem, SolverError
from ..exudyn_settings import quiet_settings
from . import bodies2d, bodies3d, flexible_body
from .base import PantographHandles, StripHandles
from .bodies2d import BodyItems
from .cam import CamProfile, design_cam, static_contact_force
from .control import PressureController
from .linkage import Linkage
from .strip_seat import StripItems, StripSeat, add_strip

esym = exu.symbolic
HUB_MASS, HUB_INERTIA = 0.01, 1e-4   # kg, kg m^2: numerical pivot hub of a flexible actuated arm (_pivot_hub)
_HIDDEN = {'show': False, 'drawSize': -1.0, 'color': [-1.0] * 4}


@dataclass(kw_only=True)
class MultibodyHandles(PantographHandles):
    """The multibody pantograph in a system: the common handles plus what its tests and studies use."""

    controller: PressureController
    set_speed: Callable[[exu.MainSystem, float], None]   # new train speed (m/s): set-point and aero force
    layout: "Layout"
    built: "Built"
    static_strip_forces: list[float]   # N per strip at the static start
    static_residual: float = 0.0       # the static solve's residual (Exudyn's Newton norm)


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
    dimensions: int = 2         # 2: planar bodies (bodies2d); 3: 3D bodies (bodies3d)

    @property
    def bodies(self) -> ModuleType:
        """The module that creates this linkage's nodes, bodies and joints."""
        return bodies3d if self.dimensions == 3 else bodies2d


@dataclass
class Built:
    """Items created by :func:`_add_pantograph` (private: the public record is PantographHandles)."""

    nodes: list[int] = field(default_factory=list)           # every node, in creation order
    body_nodes: dict[str, int] = field(default_factory=dict)
    bodies: dict[str, int] = field(default_factory=dict)
    markers: dict[str, Callable[[np.ndarray, bool], int]] = field(default_factory=dict)  # per body: marker(point, rigid)
    ground_coordinate: int = -1
    piston: int = -1
    aero_load: int = -1
    sensor_arm: int = -1
    arm_node: int = -1            # the node whose rotation coordinate the piston turns (arm or pivot hub)
    bushings: list[int] = field(default_factory=list)       # CartesianSpringDamper per bushing joint
    strips: list[StripItems] = field(default_factory=list)  # per strip: its bodies, suspension, bushing
    items: dict[str, BodyItems] = field(default_factory=dict)  # per body: what its builder made (markers)

    @property
    def strip_nodes(self) -> list[int]:
        return [s.node for s in self.strips]

    @property
    def strip_markers(self) -> list[int]:
        """MarkerNodeCoordinate on each strip's vertical coordinate."""
        return [s.marker for s in self.strips]

    @property
    def heads(self) -> list:
        """head_suspension.HeadItems per strip."""
        return [s.head for s in self.strips]

    @property
    def suspensions(self) -> list[tuple[int, float]]:
        """(connector, preload N) of each strip's head suspension."""
        return [(s.head.connector, s.head.static_force) for s in self.strips]


def plan_layout(model: MultibodyPantograph, *, x0: float, speed: float, head_height: float,
                rail_level: float = 0.0, dimensions: int = 2) -> Layout:
    """Solve the working configuration for strips at ``head_height`` (m, system frame); the rail
    is at ``rail_level`` in that frame, the roof datum ``model.roof_height`` above the rail.
    ``dimensions``: planar (2) or 3D (3) bodies. Flexible bodies are refused in 2D (Exudyn's
    reduced-order body is 3D)."""
    if dimensions == 2:
        refuse_flexible_in_2d(model)
    link = Linkage(model)
    roof = rail_level + model.roof_height
    h = head_height - roof
    lo, hi = model.actuation.working_range
    if not lo - 1e-9 <= h <= hi + 1e-9:
        # a file the linkage cannot be assembled for: its file and key, exit 2 (not a solver failure)
        raise ConfigError([Problem(model.file, "actuation.working_range",
                                   f"strips at y = {head_height:.3f} m are {h:.3f} m above the roof datum (rail at "
                                   f"y = {rail_level:g} m, base.roof_height {model.roof_height:g} m above it), "
                                   f"outside the working range {lo:.2f}-{hi:.2f} m: the pantograph cannot reach "
                                   "the contact wire")])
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
    return Layout(model, q, phi, shift, head_height, pressure, force, aero, cam, dimensions)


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
def _rigid_body(mbs: exu.MainSystem, body: BodyModel, ref: np.ndarray, init: Callable[[int], np.ndarray],
                graphics: list, kind: ModuleType = bodies2d) -> BodyItems:
    """A rigid body of the linkage, planar or 3D (``kind``: the bodies module of the layout)."""
    return kind.rigid_body(mbs, body.mass, body.inertia, ref, init(kind.COORDINATES), np.array(body.centre_of_mass),
                           graphics)


def _body_graphics(model: MultibodyPantograph, body: str, c0: np.ndarray, width: float = 0.0) -> list:
    """Viewer drawing of a body in its own frame: a line through its joints (the bow also through
    its strip seats, plus the horns); with a ``width`` (m, 3D) two such lines at z = +-width/2
    joined at every joint, a frame across the track."""
    pts = model.point_map
    seq = [pts[j.point] for j in model.joints if body in j.bodies]
    if body == model.head_body:
        seq += [pts[s.base_point] for s in model.strip_bodies]
        seq.sort(key=lambda p: p[0])
    sides = (-width / 2, width / 2) if width > 0 else (0.0,)
    lines = [[(p[0], p[1], z) for p in seq] for z in sides] if len(seq) > 1 else []
    if width > 0:
        lines += [[(p[0], p[1], -width / 2), (p[0], p[1], width / 2)] for p in seq]
    if body == model.head_body:
        lines += [list(horn) for horn in model.horns]   # horns are lateral (z): drawn in 3D
    colour = exu.graphics.color.steelblue if body != model.head_body else exu.graphics.color.orange
    return [exu.graphics.Lines([[float(p[0] - c0[0]), float(p[1] - c0[1]), float(p[2])] for p in line], color=colour)
            for line in lines]


# one builder per body kind (config.multibody.BODY_KINDS)
_BODY_BUILDERS = {"rigid": _rigid_body, "flexible": flexible_body.linkage_body}


def tree_joints(model: MultibodyPantograph) -> set[str]:
    """Names of the joints of a spanning tree from the base, pins first (a body reached only by
    bushings hangs on one of them): in 3D these hold each body in the plane once, the others
    close loops in the plane only (pantograph/bodies3d.py)."""
    reached, tree = {model.base_name}, set()
    for kinds in (("revolute",), ("revolute", "bushing")):
        grown = True
        while grown:
            grown = False
            for j in model.joints:
                a, b = j.bodies
                if j.type in kinds and (a in reached) != (b in reached):
                    reached |= {a, b}
                    tree.add(j.name)
                    grown = True
    return tree


class _Assembly:
    """Adds the pantograph's items to ``mbs`` step by step (base, bodies, joints, actuation, strips,
    aerodynamic load), in the order that numbers them; ``initial`` are node coordinates
    (displacements) in creation order."""

    def __init__(self, mbs: exu.MainSystem, layout: Layout, keep: list, initial: list | None,
                 quasi_static: bool = False):
        self.mbs, self.layout, self.keep, self.m = mbs, layout, keep, layout.model
        self.b = layout.bodies    # bodies2d or bodies3d
        self.quasi_static = quasi_static  # pneumatic head suspensions at their supply pressure (a static solve)
        self.link = Linkage(self.m)
        self.pts = self.link.points
        self.out = Built()
        self.items: dict[str, BodyItems] = {}
        self._init = iter(initial) if initial is not None else None
        self._arm_start = np.zeros(self.b.COORDINATES)   # a flexible actuated arm's start (its pivot hub)

    def init(self, n: int) -> np.ndarray:
        return np.asarray(next(self._init), float) if self._init is not None else np.zeros(n)

    def marker(self, body: str, p_draw: np.ndarray, rigid: bool = False) -> int:
        return self.items[body].marker(p_draw, rigid)

    def _register(self, name: str, body: BodyItems) -> None:
        self.items[name] = body
        self.out.nodes.extend(body.nodes)
        self.out.body_nodes[name] = body.node
        self.out.bodies[name] = body.obj
        self.out.markers[name] = body.marker
        self.out.items[name] = body

    def base(self) -> None:
        """Ground, and the base frame held to the roof; its height may follow the car body."""
        mbs, m, out = self.mbs, self.m, self.out
        gnode = mbs.AddNode(eii.NodePointGround(visualization=_HIDDEN))
        out.ground_coordinate = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=gnode, coordinate=0))
        base_ref = np.array([self.layout.shift[0], self.layout.shift[1], 0.0])
        initial = self.init(self.b.COORDINATES)
        motion = 0
        if m.excitation.active:
            motion = CreateSymbolicUserFunction(mbs, _base_motion(m.excitation.amplitude, m.excitation.frequency),
                                                'offsetUserFunction', itemTypeName='ObjectConnectorCoordinate')
            self.keep.append(motion)
        self._register(m.base_name, self.b.held_frame(mbs, base_ref, initial, out.ground_coordinate, motion))

    def bodies(self) -> None:
        for i, b in enumerate(self.m.bodies):
            width = b.width if self.layout.dimensions == 3 else 0.0   # the planar drawing stays a line
            graphics = _body_graphics(self.m, b.name, np.array(b.centre_of_mass), width)
            init = self.init
            if b.flexible is not None and self.m.actuation is not None and b.name == self.m.actuation.body:
                def init(n: int) -> np.ndarray:   # the pivot hub starts at the arm's static rotation
                    self._arm_start = self.init(n)
                    return self._arm_start
            self._register(b.name, _BODY_BUILDERS[b.kind](self.mbs, b, self.layout.pose_q[i], init, graphics, self.b))

    def joints(self) -> None:
        # a joint on a flexible body holds it out of the plane as a tree joint does: its deformation
        # removes the redundancy that makes loop-closing joints planar for rigid bodies (planar pins
        # left the rods free out of the plane: spurious 5.9 and 7.5 Hz cantilever modes)
        tree = tree_joints(self.m) | {j.name for j in self.m.joints
                                      if any(self.m.body(b).flexible is not None for b in j.bodies if b != self.m.base_name)}
        for j in self.m.joints:
            mk = [self.marker(b, self.pts[j.point], self.b.RIGID_JOINT_MARKERS) for b in j.bodies]
            if j.type == "revolute":
                self.b.revolute(self.mbs, mk, j.name in tree)
            else:
                self.out.bushings.append(self.b.bushing(self.mbs, mk, j.stiffness, j.damping, j.name in tree))

    def actuation(self) -> None:
        """Piston torque through the cam and the base damper on the lower arm's rotation; its sensor."""
        mbs, m, out, layout = self.mbs, self.m, self.out, self.layout
        if isinstance(self.items[m.actuation.body], flexible_body.FlexibleBodyItems):
            arm = self._pivot_hub()
        else:
            arm = out.body_nodes[m.actuation.body]
        arm_rot = self.b.coordinate_marker(mbs, arm, self.b.ROTATION)
        piston_fn = CreateSymbolicUserFunction(mbs, _piston_law(layout.cam, layout.phi), 'springForceUserFunction',
                                               itemTypeName='ObjectConnectorCoordinateSpringDamper')
        damper_fn = CreateSymbolicUserFunction(mbs, _damper_law(m.actuation.damper_raising,
                                                                m.actuation.damper_lowering),
                                               'springForceUserFunction',
                                               itemTypeName='ObjectConnectorCoordinateSpringDamper')
        self.keep.extend([piston_fn, damper_fn])
        out.piston = mbs.AddObject(eii.ObjectConnectorCoordinateSpringDamper(
            markerNumbers=[out.ground_coordinate, arm_rot], stiffness=layout.pressure * m.actuation.piston_area,
            springForceUserFunction=piston_fn, visualization=_HIDDEN))
        mbs.AddObject(eii.ObjectConnectorCoordinateSpringDamper(
            markerNumbers=[out.ground_coordinate, arm_rot], springForceUserFunction=damper_fn, visualization=_HIDDEN))
        out.arm_node = arm
        out.sensor_arm = mbs.AddSensor(eii.SensorNode(nodeNumber=arm, outputVariableType=exu.OutputVariableType.Coordinates,
                                                      storeInternal=True, writeToFile=False))

    def _pivot_hub(self) -> int:
        """A flexible actuated arm (3D only): a light rigid hub at its pivot, welded to the arm's
        interface there; the piston and damper act on the hub's rotation coordinate as on a rigid arm's
        (same laws, sensor and static start). Why: torsional connectors on the arm's interface marker
        made modified Newton recompute its Jacobian 1.8 times per step (60 ms per step against 11 ms).
        The hub's mass and inertia are numerical (0.01 kg, 1e-4 kg m^2: under 0.1 % of the arm's)."""
        mbs, m, layout = self.mbs, self.m, self.layout
        joint = next(j for j in m.joints if j.name == m.actuation.joint)
        i = [b.name for b in m.bodies].index(m.actuation.body)
        p = np.asarray(self.pts[joint.point], float)
        ref = np.array([p[0] + layout.shift[0], p[1] + layout.shift[1], layout.pose_q[i, 2]])
        start = np.zeros(self.b.COORDINATES)
        start[self.b.ROTATION] = self._arm_start[self.b.ROTATION]
        hub = self.b.rigid_body(mbs, HUB_MASS, HUB_INERTIA, ref, start, p, [])
        # the weld's hub frame is turned by the FE frame's angle, so it coincides with the arm's interface frame
        angle = flexible_body.frame_angle(m.body(m.actuation.body).flexible)
        on_hub = mbs.AddMarker(eii.MarkerBodyRigid(bodyNumber=hub.obj, localHT=exu.HT(
            rotation=flexible_body.rotation_z(angle), translation=[0.0, 0.0, 0.0])))
        mbs.AddObject(eii.ObjectJointGeneric(
            markerNumbers=[self.marker(m.actuation.body, p, rigid=True), on_hub], constrainedAxes=[1] * 6,
            visualization=eii.VObjectJointGeneric(show=False)))
        self.out.nodes.append(hub.node)
        return hub.node

    def strips(self) -> None:
        """Strips: rigid bodies sliding on the bow's vertical axis, each on its own head suspension,
        directly or through a bushing and a carrier (pantograph/strip_seat.py)."""
        mbs, m, layout, out = self.mbs, self.m, self.layout, self.out
        head_i = [b.name for b in m.bodies].index(m.head_body)
        bow_rot = float(layout.pose_q[head_i, 2])
        rot = np.array([[np.cos(bow_rot), -np.sin(bow_rot)], [np.sin(bow_rot), np.cos(bow_rot)]])
        axis = rot @ np.array([0.0, 1.0])
        share = layout.contact_force / len(m.strip_bodies)
        for s in m.strip_bodies:
            base_pt = self.link.body_point(layout.pose_q - np.r_[layout.shift, 0.0], m.head_body,
                                           self.pts[s.base_point]) + layout.shift
            along = (layout.head_height - base_pt[1]) / axis[1]
            seat = StripSeat(base_pt, axis, along, bow_rot,
                             lambda rigid, s=s: self.marker(m.head_body, self.pts[s.base_point], rigid),
                             self.items[m.head_body].marker_turn)
            strip = add_strip(mbs, self.b, s, seat, self.init, share, self.keep, self.quasi_static)
            out.nodes.extend(strip.nodes)
            out.strips.append(strip)

    def aerodynamic_load(self) -> None:
        """Aerodynamic uplift on the bow, at the centre of the strips."""
        centre = np.mean([self.pts[s.base_point] for s in self.m.strip_bodies], axis=0)
        self.out.aero_load = self.mbs.AddLoad(eii.LoadForceVector(markerNumber=self.marker(self.m.head_body, centre),
                                                                  loadVector=[0.0, self.layout.aero, 0.0]))


def _add_pantograph(mbs: exu.MainSystem, layout: Layout, keep: list, initial: list | None,
                    quasi_static: bool = False) -> Built:
    """Add every item; ``initial`` are node coordinates (displacements) in creation order;
    ``quasi_static``: pneumatic head suspensions at their supply pressure (a static solve)."""
    a = _Assembly(mbs, layout, keep, initial, quasi_static)
    a.base()
    a.bodies()
    a.joints()
    a.actuation()
    a.strips()
    a.aerodynamic_load()
    return a.out


# -- statics --------------------------------------------------------------------------------
@dataclass
class StaticState:
    coordinates: list[np.ndarray]   # per node of Built.nodes: displacement from the reference
    strip_forces: list[float]       # N, contact force of each strip (pushing the wire up +)
    residual: float = 0.0           # Exudyn's static residual at convergence (its Newton norm)
    iterations: int = 0             # Newton iterations of the static solve


def linkage_static_settings() -> exu.SimulationSettings:
    ss = quiet_settings()
    ss.solution.sensors.writeHeader = False
    ss.staticSolver.newton.relativeTolerance = 1e-10
    ss.staticSolver.newton.absoluteTolerance = 1e-8
    return ss


def solve_static_state(layout: Layout, initial: list | None = None) -> StaticState:
    """Hold the strips at the head height in a private system and solve statics: gives the exact
    equilibrium (bushing deflections, spring-box strokes) and the static contact force per strip.
    ``initial``: node coordinates to start Newton from (creation order, as ``_add_pantograph``
    takes them), e.g. the rigid twin's equilibrium for a flexible pantograph."""
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    keep: list = []
    built = _add_pantograph(mbs, layout, keep, initial, quasi_static=True)
    holds = [mbs.AddObject(eii.ObjectConnectorCoordinate(markerNumbers=[built.ground_coordinate, mk],
                                                         visualization=_HIDDEN)) for mk in built.strip_markers]
    mbs.Assemble()
    ss = linkage_static_settings()
    ok = mbs.SolveStatic(ss)
    solver = mbs.sys['staticSolver']
    residual = float(solver.conv.residual) if hasattr(solver, 'conv') else 0.0
    iterations = int(solver.it.newtonStepsCount) if hasattr(solver, 'it') else 0
    if not ok:
        raise SolverError(f"static equilibrium of {layout.model.name} at {layout.head_height:.3f} m failed "
                          f"(residual {residual:.3g})")
    coords = [np.array(mbs.GetNodeOutput(n, exu.OutputVariableType.Coordinates)) for n in built.nodes]
    # after a *static* solve a CoordinateConstraint's Force output is the force it applies to the
    # strip (up +); the strip pushes the wire with the opposite (after a dynamic solve the sign flips)
    forces = [-float(mbs.GetObjectOutput(h, exu.OutputVariableType.Force)) for h in holds]
    return StaticState(coords, forces, residual, iterations)


def has_flexible_bodies(model: MultibodyPantograph) -> bool:
    return any(b.flexible is not None for b in model.bodies)


def static_states(layout: Layout) -> tuple[StaticState, StaticState]:
    """(the rigid twin's equilibrium, the pantograph's own). A rigid linkage: the same state twice.
    A flexible one is built at its rigid twin's pose (``flexible_body.rigid_twin``: the joints'
    positions there are a consistent start, the bodies undeformed) and solved from it: the reduced
    coordinates take their static deformation, so a run starts settled (measured: 5-6 Newton
    steps, under 0.5 s, for the shipped flexible files; docs/flexible-bodies.md)."""
    twin = solve_static_state(dataclasses.replace(layout, model=flexible_body.rigid_twin(layout.model)))
    if not has_flexible_bodies(layout.model):
        return twin, twin
    return twin, solve_static_state(layout, initial=twin.coordinates)


def _start_settled(mbs: exu.MainSystem, nodes: list[int], static: StaticState) -> None:
    """Write a static state into the nodes' initial coordinates (nodes in creation order)."""
    for node, q in zip(nodes, static.coordinates):
        if len(q):
            mbs.SetNodeParameter(node, "initialCoordinates", [float(v) for v in q])


# -- the builder ----------------------------------------------------------------------------
def _pressure_controller(layout: Layout, built: Built, settled: StaticState | None, speed: float) -> PressureController:
    """The pressure loop at the set-point; its chamber at the piston stroke of the start. A settled
    flexible linkage (``settled``): the settled arm's stroke, else the controller's air spring sees the
    static deflection as a stroke in its first step (-1.5 % of the force after 0.1 s, measured). A
    rigid one keeps the planned stroke (its static rotation differs by ~1e-8 rad: results unchanged)."""
    m = layout.model
    arm = 0.0 if settled is None else float(settled.coordinates[built.nodes.index(built.arm_node)][layout.bodies.ROTATION])
    return PressureController(m.control, m.actuation.piston_area, speed, pressure=layout.pressure,
                              stroke=layout.cam.stroke(layout.phi + arm))


def _signals(model: MultibodyPantograph, built, controller, stroke, arm_rotation) -> dict:
    """The recorded signals of a multibody pantograph: its pressure loop, piston and arm, and each
    strip's head (and bushing) stroke."""
    signals = {
        "pressure": lambda mbs_: controller.pressure,
        "pressure_setpoint": lambda mbs_: controller.setpoint(),
        "valve_command": lambda mbs_: controller.command,
        "piston_force": lambda mbs_: controller.force,
        "piston_stroke": stroke,
        "lower_arm_rotation": arm_rotation,
    }
    for s_model, strip in zip(model.strips, built.strips):
        signals[f"{s_model.name}_head_stroke_m"] = strip.head.stroke
        if strip.bushing_stroke is not None:
            signals[f"{s_model.name}_bushing_stroke_m"] = strip.bushing_stroke
    return signals


def build_multibody(mbs: exu.MainSystem, model: MultibodyPantograph, *, name: str, x0: float, speed: float,
                    head_height: float, keep: list, rail_level: float = 0.0, dimensions: int = 2) -> MultibodyHandles:
    """Add the multibody pantograph to ``mbs`` in static equilibrium with its strips at
    ``head_height`` (m) and the pressure at the set-point for ``speed`` (m/s). The linkage's working
    height is ``head_height - rail_level - model.roof_height``: pass ``rail_level`` (y of the rail
    in the system frame) when the frame's origin is not the rail, e.g. -5.3 m for a contact wire
    at y = 0 that hangs 5.3 m above the rail. ``dimensions``: planar bodies (2, bodies2d) or 3D
    bodies (3, bodies3d: the same linkage, strips of real length, the viewer shows it in 3D).

    Each strip is a rigid body whose node coordinate 1 is its vertical displacement; the contact
    force goes on ``StripHandles.marker`` (a LoadCoordinate). ``handles.pre_step`` holds the
    pressure controller: call it once per step (or :func:`install_pre_step` for a plain run)."""
    layout = plan_layout(model, x0=x0, speed=speed, head_height=head_height, rail_level=rail_level,
                         dimensions=dimensions)
    # flexible bodies are placed at the rigid twin's equilibrium, then start at their own (static_states)
    twin, static = static_states(layout)
    built = _add_pantograph(mbs, layout, keep, twin.coordinates)
    if static is not twin:
        _start_settled(mbs, built.nodes, static)

    strips = []
    for s_model, s_body, node, marker in zip(model.strips, model.strip_bodies, built.strip_nodes, built.strip_markers):
        ref_y = float(mbs.GetNodeParameter(node, 'referenceCoordinates')[1])
        strips.append(StripHandles(s_model.name, s_model.x_offset, node, 1, marker, ref_y))

    controller = _pressure_controller(layout, built, static if static is not twin else None, speed)
    cam, phi_ref = layout.cam, layout.phi
    sensor, piston, aero_load = built.sensor_arm, built.piston, built.aero_load
    rotation = layout.bodies.ROTATION

    def arm_rotation(mbs_: exu.MainSystem) -> float:
        return phi_ref + float(mbs_.GetSensorValues(sensor)[rotation])

    def pressure_control(mbs_: exu.MainSystem, t: float) -> None:
        force = controller.step(t, cam.stroke(arm_rotation(mbs_)))
        mbs_.SetObjectParameter(piston, 'stiffness', force)

    def set_speed(mbs_: exu.MainSystem, speed_m_s: float) -> None:
        """Change the train speed: new pressure set-point and aerodynamic force."""
        controller.speed = speed_m_s
        mbs_.SetLoadParameter(aero_load, 'loadVector', [0.0, model.aerodynamic_force(speed_m_s), 0.0])

    signals = _signals(model, built, controller, lambda mbs_: cam.stroke(arm_rotation(mbs_)), arm_rotation)
    start_state = dataclasses.asdict(controller)

    def reset_controller(mbs_: exu.MainSystem) -> None:
        for key, value in start_state.items():
            if key != "control":
                setattr(controller, key, value)
        mbs_.SetObjectParameter(piston, "stiffness", controller.force)

    probes = {key: (built.bodies[body], body_local_point(model.body(body), p))
              for key, (body, p) in response_points(model).items()}
    return MultibodyHandles(
        name, x0, strips, float(sum(static.strip_forces)), list(built.nodes), [pressure_control], signals, probes,
        [reset_controller], list(built.heads), controller=controller, set_speed=set_speed, layout=layout, built=built,
        static_strip_forces=static.strip_forces, static_residual=static.residual)


def body_local_point(body: BodyModel, p_draw: np.ndarray) -> list[float]:
    """A drawing-pose point in the body's own frame (a sensor's local position): from the centre of
    mass for a rigid body, in the FE frame for a flexible one (the floating frame's point: its
    deformation is not included)."""
    if body.flexible is not None:
        return [float(v) for v in flexible_body.drawing_to_local(body.flexible, p_draw)]
    return [float(p_draw[0] - body.centre_of_mass[0]), float(p_draw[1] - body.centre_of_mass[1]), 0.0]


def mean_contact_force(model: MultibodyPantograph, speed: float) -> float:
    """Static contact force (N) at the pressure set-point for this speed (m/s) plus the aerodynamic
    uplift, at the nominal working height; the builder reports the exact value at its own height.
    With flexible bodies: the settled linkage's (:func:`settled_contact_force`)."""
    if has_flexible_bodies(model):
        return settled_contact_force(model, float(speed))
    h = model.nominal_working_height
    return static_contact_force(model, h, model.control.setpoint(speed)) + model.aerodynamic_force(speed)


@lru_cache(maxsize=64)   # asked at every catenary preload and build; a static solve of the 3D linkage
def settled_contact_force(model: MultibodyPantograph, speed: float) -> float:
    """N: the static force of a flexible pantograph at its nominal working height, from the static
    solve of the linkage with its bodies deformed (:func:`static_states`). Why not the rigid force
    balance: the bodies' static deformation changes the linkage's geometry, so the same piston
    torque gives another force (full flexible file: -2.1 %), and a run preloaded with the rigid
    estimate starts off its equilibrium."""
    layout = plan_layout(model, x0=0.0, speed=speed, dimensions=3,
                         head_height=model.roof_height + model.nominal_working_height)
    return float(sum(static_states(layout)[1].strip_forces))


def response_points(model: MultibodyPantograph) -> dict[str, tuple[str, np.ndarray]]:
    """Knee (the joint of that name) and the upper arm's centre of mass, where the model has them:
    (body, point in the drawing pose)."""
    pts = model.point_map
    out: dict[str, tuple[str, np.ndarray]] = {}
    names = [b.name for b in model.bodies]
    knee = next((j for j in model.joints if j.name == "knee"), None)
    if knee is not None:
        body = knee.bodies[1] if knee.bodies[1] in names else knee.bodies[0]
        out["knee"] = (body, pts[knee.point])
    if "upper_arm" in names:
        out["upper_arm"] = ("upper_arm", np.array(model.body("upper_arm").centre_of_mass))
    return out


def install_pre_step(mbs: exu.MainSystem, handles: list[PantographHandles]) -> None:
    """For a plain ``mbs.SolveDynamic`` run: one PreStepUserFunction calling every pantograph hook."""
    hooks = [h for p in handles for h in p.pre_step]

    def pre_step(mbs_: exu.MainSystem, t: float) -> bool:
        for hook in hooks:
            hook(mbs_, t)
        return True

    mbs.SetPreStepUserFunction(pre_step)
