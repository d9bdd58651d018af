"""Multibody pantograph model files (``type: multibody``).

The linkage is data: named points given in one assembled *drawing pose* (m, x along the track,
y up, origin at the roof-level datum), rigid bodies with mass and inertia, joints that name two
bodies and a point. The actuated body (lower arm) carries the pneumatic piston torque through a
cam; each contact strip rides on its own head suspension on the bow.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import ConfigError, Problem
from .fields import Provenance, Reader
from .head_suspension import MechanicalHead, PneumaticHead, read_head_suspension
from .flexible import FlexibleBody, read_flexible
from .pantograph_base import HornModel, StripModel, read_aerodynamic
from .three_d import TubeContactLaw, read_tube_contact

# "flexible": a Craig-Bampton body (config/flexible.py); it needs the 3D pantograph to be built
BODY_KINDS = ("rigid", "flexible")
NEEDS_3D = ("flexible bodies need dimensions: 3 (Exudyn's reduced-order body sits on a 3D rigid-body node); the "
            "planar (2D) model cannot carry {bodies}: set dimensions: 3, or solver mode cosim or fast_cosim (they "
            "build the pantograph in a 3D system of its own), or use a variant of the file with rigid bodies")
JOINT_TYPES = ("revolute", "bushing")


@dataclass(frozen=True)
class BodyModel:
    name: str
    kind: str
    mass: float                          # kg
    inertia: float                       # kg m^2 about the centre of mass
    centre_of_mass: tuple[float, float]  # m, drawing pose
    flexible: FlexibleBody | None = None  # kind "flexible": geometry, material, mesh, modes, interfaces
    width: float = 0.0                   # m, across the track: the 3D drawing only (a frame of two sides)


@dataclass(frozen=True)
class JointModel:
    name: str
    type: str                   # revolute | bushing
    bodies: tuple[str, str]
    point: str
    stiffness: float = 0.0      # N/m, bushing (radial, both directions)
    damping: float = 0.0        # N s/m, bushing


HeadSuspension = MechanicalHead   # the spring box; a strip may also ride on a PneumaticHead


@dataclass(frozen=True)
class StripBushing:
    """Rubber elements between the head suspension and the strip: the suspension carries a carrier
    (spring-box plunger and strip seat), the bushing joins the carrier to the strip along the slide."""

    stiffness: float      # N/m, along the slide
    damping: float        # N s/m
    carrier_mass: float   # kg, moves with the suspension


@dataclass(frozen=True)
class StripBody:
    name: str
    base_point: str          # point on the bow under the strip
    height: float            # m, contact surface above base_point at the static position
    mass: float              # kg
    inertia: float           # kg m^2
    suspension: MechanicalHead | PneumaticHead
    length: float | None = None   # m, working length across the track (3D only; None: not given)
    crown: float = 0.0            # m, 3D profile: the strip ends lie this much below its centre
    bushing: StripBushing | None = None   # None: the suspension acts on the strip itself

    @property
    def moving_mass(self) -> float:
        """kg that the head suspension carries: the strip, and the carrier when there is a bushing."""
        return self.mass if self.bushing is None else self.mass + self.bushing.carrier_mass


@dataclass(frozen=True)
class BaseExcitation:
    """Vertical car-body motion imposed on the base frame: y = amplitude sin(2 pi f t)."""

    amplitude: float = 0.0   # m
    frequency: float = 0.0   # Hz

    @property
    def active(self) -> bool:
        return self.amplitude != 0.0 and self.frequency > 0.0


@dataclass(frozen=True)
class Actuation:
    body: str                    # the actuated body (lower arm)
    joint: str                   # its pivot on the base
    piston_area: float           # m^2
    nominal_pressure: float      # Pa (gauge) for which the cam gives static_uplift
    working_range: tuple[float, float]  # m, strip height above the roof datum
    cam_degree: int
    damper_raising: float        # N m s/rad, base damper while the arm rises
    damper_lowering: float       # N m s/rad, while it lowers


@dataclass(frozen=True)
class ControlModel:
    setpoint_speeds: tuple[float, ...]     # m/s
    setpoint_pressures: tuple[float, ...]  # Pa
    kp: float                              # 1 (valve pressure command per pressure error)
    ki: float                              # 1/s
    kd: float                              # s
    time_constant: float                   # s, valve + chamber at the dead volume
    dead_volume: float                     # m^3, chamber volume at zero piston stroke
    supply_pressure: float                 # Pa, upper limit of the valve output
    polytropic_index: float = 0.0          # chamber gas law p V^n = const under piston motion; 0: off

    def setpoint(self, speed: float) -> float:
        """Pressure set-point (Pa) at a train speed (m/s): the table, interpolated, held at its ends."""
        return float(np.interp(speed, self.setpoint_speeds, self.setpoint_pressures))


@dataclass(frozen=True)
class MultibodyPantograph:
    name: str
    file: str
    points: tuple[tuple[str, float, float], ...]   # drawing pose, m
    base_name: str
    roof_height: float                    # m, roof-level datum above rail
    excitation: BaseExcitation
    bodies: tuple[BodyModel, ...]
    joints: tuple[JointModel, ...]
    head_body: str
    strip_bodies: tuple[StripBody, ...]
    horns: tuple[tuple[tuple[float, float, float], ...], ...]  # polylines (x, y, z lateral) on the bow, drawing pose
    actuation: Actuation
    control: ControlModel
    static_uplift: float                  # N, static contact force at nominal pressure (cam design)
    nominal_working_height: float         # m, strip height above the roof datum of the nominal mean force
    aero_v2: float                        # N/(m/s)^2 on the bow
    aero_v1: float                        # N/(m/s)
    horn_tube_radius: float | None = None  # m, each horn a tube around its polyline (a switch's contact)
    horn_contact: TubeContactLaw | None = None  # the wire-on-horn penalty law
    type: str = "multibody"
    strips_key = "head.strips"            # where the file lists its strips (PantographModel)
    horn_tube_keys = ("head.horn_tube.radius", "head.horn_tube.contact")  # where a switch study asks for them
    provenance: dict[str, Provenance] = field(default_factory=dict, compare=False, repr=False)

    @property
    def point_map(self) -> dict[str, np.ndarray]:
        return {n: np.array([x, y]) for n, x, y in self.points}

    def body(self, name: str) -> BodyModel:
        return next(b for b in self.bodies if b.name == name)

    @property
    def strips(self) -> tuple[StripModel, ...]:
        """Strips with their offsets along the track from the bow centre (mean of strip base points)."""
        pts = self.point_map
        xs = [pts[s.base_point][0] for s in self.strip_bodies]
        centre = float(np.mean(xs))
        return tuple(StripModel(s.name, float(x - centre), s.length, s.crown) for s, x in zip(self.strip_bodies, xs))

    @property
    def horn_profile(self) -> HornModel | None:
        """The horns as contact geometry (3D): the bow across the horn tips (2 max |z|) and the fall
        from each horn's inner end (at the strip end) to its tip, the drawn polyline taken straight."""
        if not self.horns:
            return None
        ends = [(min(h, key=lambda p: abs(p[2])), max(h, key=lambda p: abs(p[2]))) for h in self.horns]
        width = 2.0 * max(abs(tip[2]) for _, tip in ends)
        return HornModel(width, float(np.mean([inner[1] - tip[1] for inner, tip in ends])), self.horn_tube_radius,
                         self.horn_contact)

    def parts_3d_only(self) -> tuple[str, ...]:
        # Exudyn's reduced-order (Craig-Bampton) body sits on a 3D rigid-body node
        return tuple(flexible_bodies(self))

    def aerodynamic_force(self, speed: float) -> float:
        """Aerodynamic uplift (N) on the bow at a train speed in m/s."""
        return self.aero_v2 * speed ** 2 + self.aero_v1 * speed



def _read_points(r: Reader) -> dict[str, tuple[float, float]]:
    sec = r.section("points")
    out: dict[str, tuple[float, float]] = {}
    if sec is None:
        return out
    for key in list(sec.data):
        xy = sec.quantity_list(str(key), "m", length=2)
        if len(xy) == 2:
            out[str(key)] = (xy[0], xy[1])
    return out


def _read_suspension(r: Reader | None) -> MechanicalHead | PneumaticHead:
    if r is None:
        return HeadSuspension(float("nan"), 0.0, 0.0, 0.0, 0.0)
    return read_head_suspension(r)


def _read_bushing(r: Reader | None) -> StripBushing | None:
    if r is None:
        return None
    bushing = StripBushing(r.parameter("stiffness", "N/m", positive=True),
                           r.parameter("damping", "N*s/m", minimum=0.0),
                           r.parameter("carrier_mass", "kg", positive=True))
    r.finish()
    return bushing


def _read_base(r: Reader) -> tuple[str, float, BaseExcitation]:
    """The base frame: fixed to the car roof, optionally moved vertically."""
    base = r.section("base")
    base_name, roof, exc = "base", float("nan"), BaseExcitation()
    if base is not None:
        base_name = base.string("name", default="base")
        roof = base.parameter("roof_height", "m", positive=True)
        ex = base.section("excitation", required=False)
        if ex is not None:
            exc = BaseExcitation(ex.quantity("amplitude", "m", default=0.0),
                                 ex.quantity("frequency", "Hz", default=0.0, minimum=0.0))
            ex.finish()
        base.finish()
    return base_name, roof, exc


def _read_flexible_body(b: Reader, name: str, points: dict[str, tuple[float, float]]) -> BodyModel:
    """A ``kind: flexible`` body: its mass, centre of mass and inertia follow from the geometry."""
    for key in ("mass", "inertia", "centre_of_mass"):
        if b.has(key):
            b.error(key, f"a flexible body's {key.replace('_', ' ')} follows from its 'flexible' geometry and "
                         "material; remove this key")
    sec = b.section("flexible")
    if sec is None:
        return BodyModel(name, "flexible", float("nan"), float("nan"), (float("nan"), float("nan")))
    flex = read_flexible(sec, points)
    return BodyModel(name, "flexible", flex.mass, flex.inertia, flex.centre_of_mass, flex)


def _read_bodies(r: Reader, base_name: str, points: dict[str, tuple[float, float]]) -> list[BodyModel]:
    bodies = []
    for b in r.sections("bodies"):
        name, kind = b.string("name"), b.choice("kind", BODY_KINDS, default="rigid")
        if kind == "flexible":
            bodies.append(_read_flexible_body(b, name, points))
            b.finish()
            continue
        com = b.quantity_list("centre_of_mass", "m", length=2)
        bodies.append(BodyModel(
            name=name, kind=kind, mass=b.parameter("mass", "kg", positive=True),
            inertia=b.parameter("inertia", "kg*m**2", positive=True),
            centre_of_mass=tuple(com) if len(com) == 2 else (float("nan"), float("nan")),
            width=b.quantity("width", "m", default=0.0, minimum=0.0)))
        b.finish()
    body_names = [b.name for b in bodies]
    if len(set(body_names)) != len(body_names):
        r.error("bodies", f"body names must be unique, got {body_names}")
    if base_name in body_names:
        r.error("bodies", f"'{base_name}' is the base frame; do not list it as a moving body")
    return bodies


def _read_joint_bodies(j: Reader, known_bodies: set[str]) -> tuple[str, str]:
    pair = j.data.get("bodies") if j.has("bodies") else None
    if not (isinstance(pair, list) and len(pair) == 2 and all(isinstance(p, str) for p in pair)):
        j.error("bodies", "expected a list of two body names")
        return "", ""
    for i, p in enumerate(pair):
        if p not in known_bodies:
            j.error(f"bodies[{i}]", f"body '{p}' does not exist; known bodies: {', '.join(sorted(known_bodies))}")
    if pair[0] == pair[1]:
        j.error("bodies", "a joint needs two different bodies")
    return pair[0], pair[1]


def _read_joints(r: Reader, known_bodies: set[str], need_point, n_bodies: int) -> list[JointModel]:
    joints = []
    for j in r.sections("joints"):
        jname = j.string("name")
        jtype = j.choice("type", JOINT_TYPES)
        pair = _read_joint_bodies(j, known_bodies)
        pt = j.string("point")
        need_point(j, "point", pt)
        k = c = 0.0
        if jtype == "bushing":
            k = j.parameter("stiffness", "N/m", positive=True)
            c = j.parameter("damping", "N*s/m", minimum=0.0)
        j.finish()
        joints.append(JointModel(jname, jtype, pair, pt, k, c))
    jnames = [j.name for j in joints]
    if len(set(jnames)) != len(jnames):
        r.error("joints", f"joint names must be unique, got {jnames}")
    if n_bodies and joints and 3 * n_bodies - 2 * len(joints) != 1:
        r.error("joints", f"the linkage must have one degree of freedom: {n_bodies} moving bodies "
                          f"and {len(joints)} pin joints give {3 * n_bodies - 2 * len(joints)}")
    return joints


def _read_horns(head: Reader, r: Reader, file: str) -> list[tuple]:
    raw_horns = (head.data.get("horns") or []) if head.has("horns") else []
    if not isinstance(raw_horns, list):
        head.error("horns", "expected a list of polylines (lists of [x, y, z])")
        return []
    horns = []
    for i, line in enumerate(raw_horns):
        pts = []
        if not isinstance(line, list) or len(line) < 2:
            head.error(f"horns[{i}]", "a horn is a polyline of at least two [x, y, z] points")
            continue
        for k_, xy in enumerate(line):
            sub2 = Reader(file, {"xy": xy}, head.key_path(f"horns[{i}][{k_}]"), r.problems, r.provenance)
            v = sub2.quantity_list("xy", "m", length=3)
            if len(v) == 3:
                pts.append((v[0], v[1], v[2]))
        horns.append(tuple(pts))
    return horns


def _read_horn_tube(head: Reader) -> tuple[float | None, TubeContactLaw | None]:
    """``horn_tube: {radius: ..., contact: {...}}``: the horns as tubes around their polylines, with
    their own penalty law (a switch study needs both; absent: None, None)."""
    t = head.section("horn_tube", required=False)
    if t is None:
        return None, None
    radius, law = t.parameter("radius", "m", default=None, positive=True), read_tube_contact(t)
    t.finish()
    return radius, law


def _read_head(r: Reader, file: str, body_names: list[str], need_point) -> tuple[str, list[StripBody], list]:
    """The bow, its strips on their spring boxes, and the horns."""
    head = r.section("head")
    if head is None:
        return "", [], ([], (None, None))
    head_body = head.string("body")
    if head_body and head_body not in body_names:
        head.error("body", f"body '{head_body}' does not exist")
    strip_bodies = []
    for s in head.sections("strips"):
        sb = StripBody(
            name=s.string("name"), base_point=s.string("base_point"),
            height=s.parameter("height", "m", positive=True),
            mass=s.parameter("mass", "kg", positive=True),
            inertia=s.parameter("inertia", "kg*m**2", positive=True),
            suspension=_read_suspension(s.section("suspension")),
            length=s.parameter("length", "m", default=None, positive=True),
            crown=s.parameter("crown", "m", default=0.0, minimum=0.0),
            bushing=_read_bushing(s.section("bushing", required=False)))
        need_point(s, "base_point", sb.base_point)
        s.finish()
        strip_bodies.append(sb)
    snames = [s.name for s in strip_bodies]
    if len(set(snames)) != len(snames):
        head.error("strips", f"strip names must be unique, got {snames}")
    horns = _read_horns(head, r, file)
    _check_horns_continue_the_strips(head, horns, [s.length for s in strip_bodies if s.length])
    tube = _read_horn_tube(head)
    head.finish()
    return head_body, strip_bodies, (horns, tube)


HORN_GAP = 0.05  # m: a horn starting farther than this from the strips' end leaves a gap a wire falls into


def _check_horns_continue_the_strips(head: Reader, horns: list[tuple], strip_lengths: list[float]) -> None:
    """Each horn runs outward from the strips' end on one side and falls away (never rises): a horn
    drawn inside the strips, with a gap, back and forth, or rising would catch a wire, not guide it."""
    half = max(strip_lengths) / 2.0 if strip_lengths else None
    for i, line in enumerate(horns):
        if len(line) < 2:
            continue
        pts = sorted(line, key=lambda p: abs(p[2]))
        lateral = [abs(p[2]) for p in line]
        rising_out = all(b > a for a, b in zip(lateral, lateral[1:]))
        falling_in = all(b < a for a, b in zip(lateral, lateral[1:]))
        if not (rising_out or falling_in) or len({p[2] > 0 for p in line if p[2] != 0}) > 1:
            head.error(f"horns[{i}]", "the horn's points must run outward on one side of the bow (lateral position "
                                      f"|z| strictly monotonic, one sign), got z = {[p[2] for p in line]}")
            continue
        if any(b[1] > a[1] + 1e-9 for a, b in zip(pts, pts[1:])):
            head.error(f"horns[{i}]", "the horn must fall away from the strips towards its tip (heights "
                                      f"{[p[1] for p in pts]} m from the inner end out): a rising horn catches the wire")
        if half is not None and abs(abs(pts[0][2]) - half) > HORN_GAP:
            head.error(f"horns[{i}]", f"the horn starts at |z| = {abs(pts[0][2]):g} m, but the strips end at "
                                      f"{half:g} m (half their length): a horn continues the strip within "
                                      f"{HORN_GAP * 1e3:g} mm, neither inside it nor with a gap")


def _read_actuation(r: Reader, body_names: list[str], joints: list[JointModel], base_name: str) -> Actuation | None:
    act = r.section("actuation")
    if act is None:
        return None
    jnames = [j.name for j in joints]
    abody, ajoint = act.string("body"), act.string("joint")
    if abody and abody not in body_names:
        act.error("body", f"body '{abody}' does not exist")
    if ajoint and ajoint not in jnames:
        act.error("joint", f"joint '{ajoint}' does not exist")
    elif ajoint:
        jj = joints[jnames.index(ajoint)]
        if set(jj.bodies) != {abody, base_name}:
            act.error("joint", f"joint '{ajoint}' must join '{abody}' to the base '{base_name}'")
    wr = act.quantity_list("working_range", "m", length=2, positive=True)
    if len(wr) == 2 and not wr[0] < wr[1]:
        act.error("working_range", "expected [lowest, highest] strip height above the roof datum")
    damper = act.section("base_damper")
    cr = cl = float("nan")
    if damper is not None:
        cr = damper.parameter("raising", "N*m*s/rad", minimum=0.0)
        cl = damper.parameter("lowering", "N*m*s/rad", minimum=0.0)
        damper.finish()
    actuation = Actuation(abody, ajoint, act.parameter("piston_area", "m**2", positive=True),
                          act.parameter("nominal_pressure", "Pa", positive=True),
                          (wr[0], wr[1]) if len(wr) == 2 else (float("nan"), float("nan")),
                          act.integer("cam_degree", default=5, minimum=1), cr, cl)
    act.finish()
    return actuation


def _read_control(r: Reader) -> ControlModel | None:
    """The electronic card's speed -> pressure table, the PID and the pneumatic chamber."""
    ctl = r.section("control")
    if ctl is None:
        return None
    speeds, pressures = [], []
    for row in ctl.sections("setpoint"):
        speeds.append(row.quantity("speed", "m/s", minimum=0.0))
        pressures.append(row.quantity("pressure", "Pa", positive=True))
        row.finish()
    if any(b <= a for a, b in zip(speeds, speeds[1:])):
        ctl.error("setpoint", "speeds must increase down the table")
    pid = ctl.section("pid")
    kp = ki = kd = float("nan")
    if pid is not None:
        kp = pid.number("kp", minimum=0.0)
        ki = pid.quantity("ki", "1/s", minimum=0.0)
        kd = pid.quantity("kd", "s", default=0.0, minimum=0.0)
        pid.finish()
    pn = ctl.section("pneumatic")
    tau = vol = sup = float("nan")
    poly = 0.0
    if pn is not None:
        tau = pn.parameter("time_constant", "s", positive=True)
        vol = pn.parameter("dead_volume", "m**3", positive=True)
        sup = pn.parameter("supply_pressure", "Pa", positive=True)
        poly = pn.parameter("polytropic_index", "1", default=0.0, minimum=0.0, maximum=1.4)
        pn.finish()
    ctl.finish()
    return ControlModel(tuple(speeds), tuple(pressures), kp, ki, kd, tau, vol, sup, poly)


def _check_flexible_attachments(r: Reader, bodies: list[BodyModel], joints: list[JointModel], head_body: str,
                                strip_bodies: list[StripBody], actuation: Actuation | None) -> None:
    """Every joint (and strip seat) on a flexible body attaches at one of its interface points (a
    flexible actuated body takes the piston torque at its actuated joint: multibody._Assembly.actuation)."""
    for i, b in enumerate(bodies):
        if b.flexible is None:
            continue
        attached = [(f"joints[{k}].point", j.point) for k, j in enumerate(joints) if b.name in j.bodies]
        if b.name == head_body:   # any chord: the strips' slides are turned back to the bow's frame
            attached += [(f"head.strips[{k}].base_point", s.base_point) for k, s in enumerate(strip_bodies)]
        for key, point in attached:
            if point not in b.flexible.interfaces:
                r.error(key, f"attaches flexible body '{b.name}' at point '{point}', which is not one of its "
                             f"interfaces ({', '.join(b.flexible.interfaces) or 'none'}); list it under "
                             f"bodies[{i}].flexible.interfaces")


def flexible_bodies(model: MultibodyPantograph) -> list[str]:
    return [b.name for b in model.bodies if b.flexible is not None]


def refuse_flexible_in_2d(model: MultibodyPantograph) -> None:
    """The planar builder cannot carry a flexible body: a :class:`ConfigError` naming the file and key."""
    names = flexible_bodies(model)
    if names:
        i = next(k for k, b in enumerate(model.bodies) if b.flexible is not None)
        raise ConfigError([Problem(model.file, f"bodies[{i}].kind", NEEDS_3D.format(bodies=", ".join(names)))])


def read_multibody(data: dict, file: str) -> MultibodyPantograph:
    """Validate a ``type: multibody`` mapping; every problem is reported with its key path."""
    r = Reader(file, data)
    name = r.string("name", default=Path(file).stem)
    r.string("description", default="")
    r.choice("type", ("multibody",))
    points = _read_points(r)

    def need_point(rd: Reader, key: str, value: str) -> None:
        if value and value not in points:
            rd.error(key, f"point '{value}' is not defined under 'points'")

    base_name, roof, exc = _read_base(r)
    bodies = _read_bodies(r, base_name, points)
    body_names = [b.name for b in bodies]
    joints = _read_joints(r, set(body_names) | {base_name}, need_point, len(bodies))
    head_body, strip_bodies, (horns, (tube_radius, horn_law)) = _read_head(r, file, body_names, need_point)
    actuation = _read_actuation(r, body_names, joints, base_name)
    control = _read_control(r)
    uplift = r.parameter("static_uplift", "N", positive=True)
    wh = r.quantity("nominal_working_height", "m", positive=True)
    a2, a1 = read_aerodynamic(r)
    r.finish()
    _check_flexible_attachments(r, bodies, joints, head_body, strip_bodies, actuation)
    if actuation is not None and not np.isnan(actuation.working_range[0]) and \
            not actuation.working_range[0] <= wh <= actuation.working_range[1]:
        r.error("nominal_working_height", "must lie inside actuation.working_range")
    r.raise_if_problems()
    return MultibodyPantograph(
        name=name, file=file, points=tuple((k, v[0], v[1]) for k, v in points.items()),
        base_name=base_name, roof_height=roof, excitation=exc, bodies=tuple(bodies), joints=tuple(joints),
        head_body=head_body, strip_bodies=tuple(strip_bodies), horns=tuple(horns), actuation=actuation,
        control=control, static_uplift=uplift, nominal_working_height=wh, aero_v2=a2, aero_v1=a1,
        horn_tube_radius=tube_radius, horn_contact=horn_law, provenance=dict(r.provenance))
