"""What each key of a pantocat file means, in one line: the words of the file reference and of the
JSON Schemas' descriptions. Types, units, defaults and bounds are not written here: they come from
the readers themselves (config/schema.py records them as the readers read).

A meaning is looked up by the longest tail of the key's path found in the kind's table, then in
:data:`COMMON` (``tension`` means the same wherever it is). A meaning starting with ``3D only``
marks a key only a ``dimensions: 3`` run uses. ``tests/config/test_file_reference.py`` fails on a
key without a meaning and on a meaning no key uses.
"""
from __future__ import annotations

from typing import Any

THREE_D = "3D only"
VARIANT_OF = ("the base file this one varies (relative to this file, or a shipped pantograph's name): its keys "
              "are laid over the base's; 'key: null' removes a key, {name: x, remove: true} a named list item")

# the choice keys that decide which other keys a mapping has (a head suspension's type, a body's kind)
DISCRIMINATORS = ("type", "shape", "kind")
# mappings whose keys the user names (segments of the path, '*' in the tree)
FREE_NAMES: dict[str, tuple[tuple[str, ...], ...]] = {"multibody": (("points",),), "switch-map": (("pantographs",),)}
# a reader's internal key read as the value of its parent
ALIASES: dict[str, dict[tuple[str, ...], tuple[str, ...]]] = {
    "multibody": {("head", "horns", "[]", "[]", "xy"): ("head", "horns", "[]", "[]")}}

_PAIR_OF_NAMES = {"type": "array", "items": {"type": "string"}, "minItems": 2, "maxItems": 2}
_NAMES = {"type": "array", "items": {"type": "string"}, "minItems": 1}
# a quantity starts with a number (units.parse_quantity); one with a unit has something after it
NUMBER = r"^\s*[+\-\u2212]?(\d+\.?\d*|\.\d+)([eE][+\-\u2212]?\d+)?"
WITH_UNIT = NUMBER + r"\s*\S"
_WITH_UNIT = {"type": "string", "pattern": WITH_UNIT}
# JSON Schemas of keys a reader takes whole (``Reader.has`` and its own checks)
SCHEMAS: dict[str, dict[str, dict[str, Any]]] = {
    "catenary": {"droppers.positions_per_span": {"type": "array", "items": {"type": "array", "items": _WITH_UNIT}}},
    "multibody": {"joints[].bodies": _PAIR_OF_NAMES, "bodies[].flexible.axis": _PAIR_OF_NAMES,
                  "bodies[].flexible.interfaces": _NAMES, "bodies[].flexible.members[].points": _PAIR_OF_NAMES,
                  "head.horns": {"type": "array", "items": {"type": "array", "minItems": 2}}},
    "simulation": {"dimensions": {"enum": [2, 3]},
},
    "validation": {f"cases[].ranges.{q}": {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2}
                   for q in ("mean_N", "std_N", "stat_max_N", "stat_min_N", "max_N", "min_N", "contact_loss_pct",
                             "uplift_max_mm")},
    "sweep": {"grid[].values": {"type": "array", "minItems": 1},
              "cases[].parameters": {"type": "object", "minProperties": 1}},
    "optimisation": {"variables[].bounds": {"type": "array", "minItems": 2, "maxItems": 2},
                     "objective": {"anyOf": [{"enum": ["std_N", "max_N", "stat_max_N", "en50367"]},
                                             {"type": "object", "required": ["weighted"]}]}},
}

# defaults that depend on other keys or on the file (the readers compute them)
DEFAULTS: dict[str, dict[str, str]] = {
    "catenary": {"mesh.support_grading": "element_length / 8", "contact_wire_height": "5.3 m (assumed)",
                 "encumbrance": "0 m for a trolley line", "stagger": "none (no stagger)"},
    "multibody": {"bodies[].flexible.length": "the distance of the axis points",
                  "bodies[].flexible.interface_radius": "1.25 x the largest outer radius of the members there",
                  "bodies[].flexible.members[].outer_diameter": "the frame's outer_diameter"},
    "simulation": {"pantographs[].name": "pantograph 1, 2, ...", "solver.wire_model": "the solver's own",
                   "solver.newton_tolerance": "the solver's own (1e-4 on ANCF wires, 1e-5 on linear ones)",
                   "solver.graded_mesh": "off (an option for monolithic and cosim on ANCF wires)",
                   "solver.mb_max_step": "time_step / 4", "dimensions": "`2`"},
    "optimisation": {"objective": "`std_N`"},
    "switch": {"end": "crossing.position + 2 m"},
    "switch-map": {"pantographs": "the switch study's pantograph", "preloads": "each strip's static share"},
}
for _kind in ("catenary", "switch-line", "lumped", "multibody", "simulation", "sweep", "optimisation", "tolerance",
              "switch", "switch-map"):
    DEFAULTS.setdefault(_kind, {})["name"] = "the file's name"

COMMON: dict[str, str] = {
    "name": "a name for tables, figures and reports",
    "description": "free text about the file",
    "mass_per_length": "mass per unit length",
    "tension": "tension held by the tensioning device",
    "axial_stiffness": "axial stiffness EA",
    "bending_stiffness": "bending stiffness EI",
    "axial_damping": "axial damping (force per axial strain rate)",
    "bending_damping": "bending damping (moment per curvature rate)",
    "tensioning": "how each end is held",
    "tensioning.left": "the first end: balance_weight (constant tension) or fixed_anchor",
    "tensioning.right": "the last end: balance_weight (constant tension) or fixed_anchor",
    "lateral_stiffness": "3D only: lateral stiffness of the hold at each support",
    "simulation": "the simulation file the study starts from (relative to this file, or a shipped study's name)",
    "v2_coefficient": "aerodynamic uplift a in F = a v^2 + b v, on the head",
    "v1_coefficient": "aerodynamic uplift b in F = a v^2 + b v, on the head",
    "aerodynamic": "aerodynamic uplift on the head, F = a v^2 + b v (absent: none)",
    "static_uplift": "static uplift force at standstill",
}

_HEAD = {
    "type": "mechanical (spring, damper, bump stops) or pneumatic (a cylinder fed through an orifice)",
    "stiffness": "spring stiffness (pneumatic: the parallel spring, may be 0)",
    "damping": "viscous damping in parallel with the spring",
    "travel_up": "mechanical: free travel upwards before the bump stop",
    "travel_down": "mechanical: free travel downwards before the bump stop",
    "stop_stiffness": "stiffness of the end stops",
    "piston_area": "pneumatic: piston area (cap side)",
    "rod_area": "pneumatic: piston rod area (smaller than the piston's)",
    "dead_volume_cap": "pneumatic: air volume of the cap chamber at mid stroke",
    "dead_volume_rod": "pneumatic: air volume of the rod chamber at mid stroke",
    "polytropic_index": "pneumatic: polytropic index of the air (1 isothermal to 1.4 adiabatic)",
    "supply_pressure": "pneumatic: supply pressure behind the orifice",
    "orifice": "pneumatic: orifice conductance, flow per pressure difference",
    "valve_closing_pressure": "pneumatic: pressure difference at which the check valve closes",
    "valve_leakage": "pneumatic: share of the orifice flow the closed valve still passes",
    "working_zone": "pneumatic: the zone around mid stroke where the spring works before the stops",
    "stroke": "pneumatic: half the piston's stroke, from mid stroke to an end",
    "friction_force": "pneumatic: Coulomb friction of the piston seals",
    "friction_velocity": "pneumatic: velocity over which the friction force builds up (regularised)",
}

# a penalty law of a wire on a tube (three_d.read_tube_law): a horn's, a switch study's strips'
_TUBE_LAW = {
    "stiffness": "penalty stiffness k of F_n = k d^e + c dd/dt (d: how deep the wire sinks into the surface)",
    "exponent": "penalty exponent e (1: linear)",
    "damping": "penalty damping c",
    "friction": "Coulomb friction coefficient against the sliding in the tangent plane",
    "slip_velocity": "sliding velocity over which the friction force builds up (regularised)",
}

MEANINGS: dict[str, dict[str, str]] = {
    "catenary": {
        "type": "simple (messenger, droppers, contact wire) or trolley (contact wire only)",
        "spans": "the spans between supports: 'count' and 'length', or 'lengths'",
        "spans.lengths": "the length of each span, in order",
        "spans.count": "number of equal spans",
        "spans.length": "length of each of the equal spans",
        "encumbrance": "system height: messenger above contact wire at the supports",
        "stagger": "3D only: lateral position of the wires at the supports ({value: ...}: the contact wire "
                   "alternates +-value)",
        "stagger.contact_wire": "3D only: the contact wire's stagger, 'alternating' or 'at_supports'",
        "stagger.messenger_wire": "3D only: the messenger's stagger (absent: as the contact wire)",
        "alternating": "3D only: +value at the first support, then -value, +value, ...",
        "at_supports": "3D only: one lateral position per support (+ right, looking in the running direction)",
        "contact_wire.provenance": "3D only: provenance of the at_supports values",
        "contact_wire.source": "3D only: source of the at_supports values",
        "messenger_wire.provenance": "3D only: provenance of the at_supports values",
        "messenger_wire.source": "3D only: source of the at_supports values",
        "contact_wire_height": "height of the contact wire above the rail at the supports (where pantographs stand)",
        "contact_wire": "the contact wire, under which the pantographs run",
        "messenger_wire": "the messenger wire, carrying the contact wire through the droppers (simple only)",
        "droppers": "the droppers hanging the contact wire from the messenger (simple only); tension only",
        "droppers.positions_per_span": "dropper positions of each span, one list per span",
        "positions_per_span[]": "the dropper positions of one span, from its first support",
        "droppers.positions": "dropper positions from each span's first support, the same in every span",
        "droppers.axial_stiffness": "EA of a dropper: its stiffness is EA / its length (or give 'stiffness')",
        "droppers.stiffness": "stiffness of one dropper in tension (or give 'axial_stiffness')",
        "droppers.mass_per_length": "dropper mass per length, scaled by each dropper's length (or 'mass')",
        "droppers.mass": "mass of one dropper, half to each clamp (or 'mass_per_length')",
        "droppers.damping": "viscous damping of a dropper, while taut",
        "droppers.clamp_mass_contact_wire": "mass of a dropper's clamp on the contact wire",
        "droppers.clamp_mass_messenger_wire": "mass of a dropper's clamp on the messenger",
        "presag": "pre-sag of the contact wire, positive downwards: 'midspan' or 'at_droppers' (absent: none)",
        "presag.at_droppers": "pre-sag at each dropper of a span, the same in every span",
        "presag.midspan": "pre-sag at mid-span, parabolic between the supports",
        "presag.provenance": "provenance of the at_droppers values",
        "presag.source": "source of the at_droppers values",
        "messenger_supports": "the messenger's support at each pole (simple only), vertically a spring",
        "steady_arms": "the contact wire's hold at each pole (steady or registration arm): vertically a spring",
        "stiffness": "vertical stiffness of the support",
        "messenger_supports.damping": "vertical damping of the support",
        "steady_arms.damping": "vertical damping of the hold",
        "messenger_supports.mass": "mass moving with the support",
        "steady_arms.mass": "mass moving with the hold",
        "mesh": "the finite-element mesh of the wires",
        "mesh.element_length": "target element length (a solver's element_length overrides it)",
        "mesh.support_grading": "length of the first element next to a support (0: no grading)",
        "gravity": "gravitational acceleration",
        "largest_stagger": "3D plausibility limit: a support's stagger beyond it is refused as a typo (raise it for a "
                           "special line)",
        "defects": "deviations of the real line from its design, acting on the form-found design (docs/defects.md)",
        "defects[].type": "dropper_length, dropper_missing, point_mass, wear, steady_arm, stagger_error or height_step",
        "defects[].description": "free text about the defect",
        "defects[].span": "the dropper's span, numbered from 1",
        "defects[].dropper": "the dropper within its span, numbered from 1",
        "defects[].support": "the support (steady arm), numbered from 1 from the line's start",
        "defects[].error": "dropper_length: + too long, - too short; steady_arm: + set too high; stagger_error "
                           "(3D only): + towards +z",
        "defects[].stiffness": "steady_arm: this arm's own vertical stiffness (absent: the line's)",
        "defects[].position": "point_mass, height_step: position along the line from its first support",
        "defects[].mass": "point_mass: a lumped mass (and its weight) on the contact wire",
        "defects[].bending_stiffness": "point_mass: bending stiffness added to the contact wire over 'length'",
        "defects[].length": "point_mass: the length centred on 'position' the added bending stiffness acts over",
        "defects[].start": "wear: start of the worn range along the line",
        "defects[].end": "wear: end of the worn range (after start)",
        "defects[].remaining_section": "wear: worn / nominal section r (0 < r <= 1): mass and EA x r, EI x r^2",
        "defects[].angle": "height_step: an unstressed kink of the contact wire, + turning upwards",
        "measured_profile": "the contact wire as a recording car measured it, the form-finding target (instead "
                            "of presag; its stagger replaces 'stagger')",
        "measured_profile.file": "CSV with columns position, height (above the rail), stagger, in m, covering the "
                                 "line (relative to this file)",
        "measured_profile.provenance": "provenance of the measured values",
        "measured_profile.source": "source of the measured values",
    },
    "lumped": {
        "type": "lumped: a chain of masses",
        "head_suspension": "the bow's suspension, strip by strip: the first mass is the bow, carried by each strip's "
                           "head suspension to the second mass",
        **{f"head_suspension.{k}": v for k, v in _HEAD.items()},
        "masses": "the chain of masses, head first; each hangs on a spring-damper to the mass below it",
        "masses[].name": "the mass's name (a parameter path names it: pantograph.masses.head.mass)",
        "masses[].mass": "the mass",
        "masses[].stops": "bump stops of this mass's link (absent: none)",
        "stops.up": "free stroke of the link upwards before the stop",
        "stops.down": "free stroke of the link downwards before the stop",
        "stops.stiffness": "stiffness of the stops",
        "masses[].stiffness": "stiffness of the link to the mass below (the last: to the car roof)",
        "masses[].damping": "damping of the link to the mass below, in parallel with its spring",
        "strips": "the contact strips on the head (absent: one strip named 'head')",
        "strips[].name": "the strip's name",
        "strips[].x_offset": "position along the track relative to the head (+: ahead)",
        "strips[].length": "3D only: working length of the strip across the track",
        "strips[].crown": "3D only: how much the strip ends lie below its centre (parabolic profile)",
        "horns": "3D only: the horns beyond the strips' working length",
        "horns.bow_width": "3D only: width of the bow across the horn tips",
        "horns.drop": "3D only: fall of the horn surface from the strip end to the horn tip",
        "horns.tube_radius": "3D only: radius of the horn as a tube around its centreline (a switch study needs "
                             "it; absent: the horn is a surface only)",
        "horns.contact": "3D only: the wire-on-horn penalty law, stiffer than the strips' (a switch study needs it)",
        **{f"horns.contact.{k}": f"3D only: {v}" for k, v in _TUBE_LAW.items()},
    },
    "multibody": {
        "type": "multibody: a linkage of rigid (or flexible) bodies joined by pins and bushings",
        "points": "named points of the drawing (x along the track, y up from the base pivot): bodies and joints "
                  "refer to them",
        "points.<name>": "a point [x, y] of the drawing",
        "base": "the base frame on the car roof",
        "base.name": "the base frame's name, as joints name it",
        "base.roof_height": "height of the roof datum (the drawing's y = 0) above the rail",
        "base.excitation": "vertical sinusoidal motion of the base (car body)",
        "excitation.amplitude": "amplitude of the base motion",
        "excitation.frequency": "frequency of the base motion",
        "bodies": "the moving bodies of the linkage",
        "bodies[].name": "the body's name",
        "bodies[].kind": "rigid, or flexible (3D only: a Craig-Bampton reduced finite-element body)",
        "bodies[].centre_of_mass": "centre of mass [x, y] in the drawing (rigid bodies)",
        "bodies[].mass": "mass of a rigid body",
        "bodies[].inertia": "moment of inertia about the centre of mass, normal to the drawing",
        "bodies[].width": "3D only: width across the track, for the drawing",
        "flexible": "3D only: the geometry, material and reduction of a flexible body",
        "flexible.shape": "tube (one straight tube along 'axis') or frame (tubes between points, 'members')",
        "outer_diameter": "outer diameter of the tube",
        "wall": "wall thickness of the tube (or give inner_diameter)",
        "inner_diameter": "inner diameter of the tube (or give wall)",
        "flexible.members": "frame: the tubes of the frame",
        "members[].points": "frame: the two points [from, to] a member joins",
        "material": "the body's material",
        "material.youngs_modulus": "Young's modulus",
        "material.poissons_ratio": "Poisson's ratio",
        "material.density": "density",
        "material.name": "the material's name",
        "flexible.mesh_size": "target size of the tetrahedral mesh",
        "flexible.modes": "number of fixed-interface normal modes kept (Craig-Bampton)",
        "flexible.tolerance": "how far an interface point may lie off the body's axis",
        "flexible.interface_radius": "frame: radius of the node set that forms an interface",
        "flexible.interfaces": "the points where the body's joints attach (boundary modes there)",
        "flexible.damping_ratio": "modal damping ratio of the kept modes",
        "flexible.axis": "tube: the two points [from, to] of its axis",
        "flexible.length": "tube: its length along the axis",
        "joints": "the joints of the linkage: the linkage has one degree of freedom",
        "joints[].name": "the joint's name",
        "joints[].type": "revolute (a pin) or bushing (a pin through a radial spring)",
        "joints[].bodies": "the two bodies [first, second] it joins (the base by its name)",
        "joints[].point": "the point it sits at",
        "joints[].stiffness": "bushing: radial stiffness",
        "joints[].damping": "bushing: radial damping",
        "head": "the bow and its strips",
        "head.body": "the body that carries the strips (the bow)",
        "head.strips": "the contact strips, each on its suspension (spring box) on the bow",
        "head.strips[].name": "the strip's name",
        "head.strips[].base_point": "the point under the strip on the bow where its suspension stands",
        "head.strips[].height": "height of the strip above its base point at mid stroke",
        "head.strips[].mass": "mass of the strip and what moves with it",
        "head.strips[].inertia": "moment of inertia of the strip",
        "head.strips[].suspension": "the strip's head suspension (spring box), mechanical or pneumatic",
        **{f"suspension.{k}": v for k, v in _HEAD.items()},
        "head.strips[].length": "3D only: working length of the strip across the track",
        "head.strips[].crown": "3D only: how much the strip ends lie below its centre (parabolic profile)",
        "head.strips[].bushing": "a rubber bushing between the suspension's carrier and the strip (absent: none)",
        "bushing.stiffness": "stiffness of the bushing",
        "bushing.damping": "damping of the bushing",
        "bushing.carrier_mass": "mass of the carrier between the suspension and the bushing",
        "head.horns": "the horns as polylines of [x, y, z] points (drawn; in 3D also contact geometry)",
        "head.horns[][]": "one point [x, y, z lateral] of a horn",
        "head.horn_tube": "3D only: the horns as tubes around their polylines (a switch study needs it)",
        "head.horn_tube.radius": "3D only: radius of each horn tube; the polyline is its top surface",
        "head.horn_tube.contact": "3D only: the wire-on-horn penalty law, stiffer than the strips'",
        **{f"head.horn_tube.contact.{k}": f"3D only: {v}" for k, v in _TUBE_LAW.items()},
        "actuation": "the raising cylinder and its cam",
        "actuation.body": "the body the cylinder turns (the lower arm)",
        "actuation.joint": "the joint of that body on the base",
        "actuation.working_range": "[lowest, highest] strip height above the roof over which the cam holds the force",
        "actuation.base_damper": "the damper at the base pivot",
        "base_damper.raising": "rotary damping while raising",
        "base_damper.lowering": "rotary damping while lowering",
        "actuation.piston_area": "effective area of the raising cylinder",
        "actuation.nominal_pressure": "pressure at which the cam gives the static uplift",
        "actuation.cam_degree": "degree of the cam's polynomial",
        "control": "the pressure control: set-point table, PID and pneumatic chamber",
        "control.setpoint": "the electronic card's table of pressure against train speed (interpolated)",
        "setpoint[].speed": "train speed of this row (increasing down the table)",
        "setpoint[].pressure": "pressure set at that speed",
        "control.pid": "the pressure controller",
        "pid.kp": "proportional gain",
        "pid.ki": "integral gain",
        "pid.kd": "derivative gain",
        "control.pneumatic": "the cylinder's air chamber",
        "pneumatic.time_constant": "first-order lag of valve and chamber",
        "pneumatic.dead_volume": "dead volume of cylinder and piping",
        "pneumatic.supply_pressure": "supply pressure",
        "pneumatic.polytropic_index": "polytropic index of the air in the chamber (0: a first-order lag only)",
        "nominal_working_height": "strip height above the roof in the nominal position (inside the working range)",
    },
    "simulation": {
        "catenary": "the catenary file (relative to this file, or a shipped model's name)",
        "speed": "train speed (below the contact wire's wave speed)",
        "pantographs": "the pantographs on the train",
        "pantographs[].name": "the pantograph's name (unique)",
        "pantographs[].model": "its pantograph file (relative to this file, or a shipped model's name)",
        "pantographs[].start": "its position along the line at t = 0",
        "pantographs[].lateral": "3D only: lateral offset and sway of its centre line",
        "lateral.offset": "3D only: lateral offset from the track centre line",
        "lateral.sway": "3D only: sinusoidal lateral sway",
        "sway.amplitude": "3D only: amplitude of the sway",
        "sway.frequency": "3D only: frequency of the sway",
        "pantographs[].mean_force": "hold the run's mean contact force here by trimming the static uplift",
        "distance": "distance travelled (or give 'duration'; absent: until the section is passed)",
        "duration": "simulated time (or give 'distance')",
        "contact": "the penalty contact law F = k g^e + c dg/dt for a penetration g > 0",
        "contact.stiffness": "penalty stiffness k",
        "contact.exponent": "exponent e of the penetration",
        "contact.damping": "contact damping c",
        "contact.friction": "friction coefficient along the wire",
        "solver": "how the equations are integrated",
        "solver.mode": "the solver: monolithic (one Exudyn system), cosim, fast (linearised catenary), fast_cosim",
        "solver.time_step": "time step (the finite-element side's in a co-simulation)",
        "solver.integrator": "time integrator",
        "solver.spectral_radius": "spectral radius at infinity of the generalized-alpha method (numerical damping)",
        "solver.element_length": "element length of the wires, overriding the catenary file's",
        "solver.newton_tolerance": "relative tolerance of the Newton iterations",
        "solver.modified_newton": "reuse the Jacobian between Newton iterations",
        "solver.reduced_integration": "the ANCF wires of the dynamics with Exudyn's reduced-order Gauss rule",
        "solver.graded_mesh": "fine elements where the pantographs run, coarser outside (false: the file's element length everywhere)",
        "solver.coarse_element_length": "the graded mesh's element length away from where the pantographs run",
        "solver.fine_margin": "the graded mesh keeps the fine elements this far beyond where the strips run",
        "solver.threads": "threads of Exudyn's residual in the monolithic solver (1: none; the same results on any number)",
        "solver.wire_model": "wires in the dynamics: ancf (non-linear cables) or tensioned_beam (linearised)",
        "solver.mb_max_step": "co-simulation: largest step on the multibody side",
        "solver.mb_tolerance": "co-simulation: tolerance of the multibody side's integrator",
        "solver.interpolation": "co-simulation: how the wire's motion is interpolated within a step",
        "analysis": "what the statistics are taken over",
        "analysis.section": "[start, end] along the line (absent: the central spans)",
        "analysis.filter": "low-pass cut-off of the contact force (EN 50317: 20 Hz)",
        "outputs": "what a run writes",
        "outputs.solution_file": "write Exudyn's solution file for the viewer",
        "outputs.write_period": "time between the solution file's frames",
        "outputs.files": "all (time series, plots) or statistics (summary.json only)",
        "dimensions": "2: planar model; 3: stagger, lateral contact position and horns",
        "realtime": "pantocat realtime: the fast catenary in a loop against a test rig (docs/realtime.md); "
                    "an offline run ignores it",
        "realtime.rate": "loop rate: one catenary step per period (the time step becomes 1 / rate)",
        "realtime.drive": "what the rig sends: force (measured contact force per strip) or displacement "
                          "(strip height)",
        "realtime.wait": "how long into a period the loop waits for the rig's message (absent: half the period)",
        "realtime.bridge_steps": "missing rig messages bridged by extrapolation in a row before the loop stops "
                                 "safely, the wire held still",
        "realtime.compensation": "the rig's known delay (actuator and messages): the wire motion sent is "
                                 "predicted this far ahead (0: off)",
        "realtime.connect_timeout": "how long the rig may take to answer the first message",
    },
    "sweep": {
        "cases": "named cases, each with the parameters it changes",
        "cases[].name": "the case's name (unique)",
        "cases[].parameters": "parameter paths and their values with units (pantograph: another file)",
        "sweep": "one parameter and its values",
        "sweep.speed": "the speeds of the cases",
        "grid": "every combination of the values of several parameters",
        "grid[].path": "the parameter's path (catenary.contact_wire.tension, pantograph.masses.head.mass, speed ...)",
        "grid[].values": "its values with their units",
    },
    "switch-line": {
        "type": "switch: a railway switch, the turnout track's contact wire coming in from the side of the bow "
                "(run by a switch study, in 3D)",
        "line_length": "length of the turnout wire along the track, anchor to anchor",
        "main_wire": "the main contact wire: a straight rigid wire along the track over the bow, or a full "
                     "catenary's contact wire (a crossed switch)",
        "main_wire.model": "rigid: a straight rigid wire; catenary: the contact wire of a catenary file, which the "
                           "turnout wire crosses (the lumped 3D pantograph at line speed: the hard spot)",
        "main_wire.catenary": "model catenary: the main line's catenary file, relative to this file",
        "main_wire.crossing_at": "model catenary: x of the crossing along the main line (inside it); the turnout "
                                 "wire's chord is measured from the main wire's static height and lateral position "
                                 "there",
        "main_wire.lateral_position": "lateral position of the main wire from the bow's centre line (+: right)",
        "main_wire.static_force": "the force with which the main wire holds the bow down",
        "crossing": "where and how the turnout wire crosses the main wire",
        "crossing.position": "x of the crossing in plan, from the turnout wire's first anchor (inside the line)",
        "crossing.horizontal_incidence": "angle of the turnout wire to the track in plan (between 0 and 90 deg)",
        "crossing.vertical_incidence": "angle at which the turnout wire rises towards the crossing in elevation "
                                       "(between 0 and 90 deg)",
        "crossing.landing_height": "height of the turnout wire above the main wire at the crossing",
        "crossing.side": "the side the turnout wire comes from: right (+z) or left",
        "turnout_wire": "the turnout track's contact wire: a pre-tensioned ANCF cable between two anchors, the data "
                        "of a catenary's contact wire and its radius",
        "turnout_wire.radius": "radius of the wire's section (its contact surface)",
        "turnout_wire.element_length": "length of the wire's ANCF elements",
    },
    "switch": {
        "study": "switch: one pass of a pantograph under a railway switch (pantocat switch, 3D)",
        "catenary": "the switch file (type: switch), relative to this file",
        "pantograph": "the pantograph file, relative to this file; its horns need tube_radius and contact",
        "speed": "train speed",
        "start": "x of the bow's centre at t = 0, along the turnout wire's line",
        "end": "x of the bow's centre at the end of the run",
        "strip_contact": "the wire-on-strip penalty law and the strips' rounded ends (the horns' law is in the "
                         "pantograph file)",
        "strip_contact.end_radius": "radius of the strips' rounded ends (a strip is a capsule)",
        **{f"strip_contact.{k}": v for k, v in _TUBE_LAW.items()},
        "time_step": "time step of the run",
    },
    "switch-map": {
        "study": "switch-map: a switch study over incidence angles and landing heights (pantocat switch-map, 3D)",
        "switch": "the switch study (study: switch) whose pass each case repeats, relative to this file",
        "pantographs": "label: pantograph file of each pantograph mapped (e.g. rigid and flexible bodies)",
        "pantographs.<name>": "a pantograph file, relative to this file; its horns need tubes",
        "grid": "the values of each axis mapped: every combination is a case",
        "grid.horizontal_incidence": "horizontal incidence angles of the turnout wire (0 to 90 deg)",
        "grid.vertical_incidence": "vertical incidence angles of the turnout wire (0 to 90 deg)",
        "grid.landing_height": "landing heights of the turnout wire above the main wire at the crossing",
        "grid.element_length": "lengths of the turnout wire's ANCF elements (a mesh convergence)",
        "grid.time_step": "time steps of the pass (a step convergence)",
        "preloads": "multibody only: each strip's spring-box force at mid stroke, one map per value",
    },
    "tolerance": {
        "cases": "number of Monte Carlo cases (at least 2), each a line with its own drawn installation errors",
        "seed": "seed of the random draws: the same seed, the same cases",
        "tolerances": "the installation tolerances: each a standard deviation sigma of a normal distribution",
        "tolerances.dropper_length": "sigma of every dropper's length error (a dropper_length defect each)",
        "tolerances.steady_arm_height": "sigma of every steady arm's height error (a steady_arm defect each)",
        "tolerances.stagger": "3D only: sigma of every support's stagger error (a stagger_error defect each)",
        "limits": "acceptance limits on each case's statistics: the share of cases within them is reported",
        "limits.mean_N": "at most this mean contact force",
        "limits.std_N": "at most this standard deviation of the contact force",
        "limits.max_N": "at most this maximum contact force",
        "limits.min_N": "at least this minimum contact force",
        "limits.contact_loss_pct": "at most this share of time out of contact, in percent",
        "limits.uplift_max_mm": "at most this uplift at the supports",
    },
    "optimisation": {
        "variables": "the design variables",
        "variables[].path": "the parameter's path",
        "variables[].bounds": "[low, high] with units",
        "objective": "what is minimised: std_N, max_N, stat_max_N, en50367, or {weighted: {std_N: 1, mean_N: ...}}",
        "constraints": "conditions a design must meet (violations are penalised)",
        "constraints.mean_force": "hold the mean contact force",
        "mean_force.target": "the mean force to hold",
        "mean_force.tolerance": "allowed relative deviation from the target",
        "constraints.contact_loss": "refuse any loss of contact",
        "constraints.piston_range": "refuse a pneumatic head's piston travelling further than this",
        "constraints.hard_stop": "refuse a head suspension reaching its hard stop",
        "penalty": "penalty per unit of constraint violation",
        "budget": "number of simulations",
        "seed": "random seed of the differential evolution",
        "population": "population size (0: chosen from the budget and the number of variables)",
    },
    "validation": {
        "name": "the validation's name",
        "provenance": "provenance of the acceptance ranges: published, secondary or assumed",
        "source": "where the ranges come from",
        "cases": "the simulations checked",
        "cases[].simulation": "the simulation file (relative to this file, or a shipped study's name)",
        "cases[].ranges": "acceptance ranges [low, high] of the case's statistics",
        "ranges.mean_N": "mean contact force, N",
        "ranges.std_N": "standard deviation of the contact force, N",
        "ranges.stat_max_N": "statistical maximum, mean + 3 sigma, N",
        "ranges.stat_min_N": "statistical minimum, mean - 3 sigma, N",
        "ranges.max_N": "largest contact force, N",
        "ranges.min_N": "smallest contact force, N",
        "ranges.contact_loss_pct": "share of time without contact, %",
        "ranges.uplift_max_mm": "largest uplift at a support, mm",
    },
}


def _tail(segments: tuple[str, ...], i: int) -> str:
    out = ""
    for s in segments[i:]:
        out += s if s == "[]" else (f".{s}" if out else s) if s != "*" else (".<name>" if out else "<name>")
    return out


def lookup(kind: str, segments: tuple[str, ...]) -> tuple[str, str] | None:
    """(table entry, meaning) of a key: the longest tail of its path in the kind's table or COMMON."""
    table = MEANINGS.get(kind, {})
    for i in range(len(segments)):
        tail = _tail(segments, i)
        for name, t in ((f"{kind}:{tail}", table), (f"common:{tail}", COMMON)):
            if tail in t:
                return name, t[tail]
    return None


def meaning(kind: str, segments: tuple[str, ...]) -> str:
    found = lookup(kind, segments)
    return found[1] if found else ""


def default_text(kind: str, path: str) -> str | None:
    """The words for a default the reader computes (None: the recorded value is the default)."""
    return DEFAULTS.get(kind, {}).get(path)
