# Generic high-speed single-arm pantograph, multibody, with every linkage body (lower arm, upper arm, both rods, bow) flexible (issue 12).
# The same linkage as generic-highspeed-multibody.yaml (its header explains the geometry). Flexible
# bodies are Craig-Bampton bodies meshed from tubes: the rods as `shape: tube`, the arms and the bow
# as `shape: frame` (tubes between drawing-pose points, one solid). Planar-frame approximation: the
# lower arm's two tubes 0.6 m apart and the upper arm's 0.4 m apart are one tube each in the drawing
# plane, and the bow's lateral extent (strip carriers, horns) is lumped into a planar frame, so these
# bodies are stiff in the plane as the real ones and too soft out of it (see docs/flexible-bodies.md).
# Tube sizes were chosen so that the masses follow the rigid file: lower arm 14.09 kg (14), upper arm
# 8.03 kg (8), tie rod 2.52 kg (2.5), levelling rod 1.51 kg (1.5), bow 6.00 kg (6); centres of mass
# and inertias follow from the tubes (bow: 0.12 kg m^2 about z against the rigid file's 1.4, which
# is m L^2/12 of its 1.7 m lateral length). The bow's point BC between the strip seats carries the
# aerodynamic force. Not a real product: every value is representative and labelled `assumed`.
# Flexible bodies need the 3D pantograph (dimensions: 3): a planar run of this file is refused.
name: Generic high-speed single-arm pantograph, fully flexible (multibody)
type: multibody
points:
  A:  [0.0 m, 0.0 m]          # lower arm on the base frame
  B:  [0.0223 m, -0.3317 m]   # lower (tie) rod on the base frame
  K:  [1.6314 m, 0.7607 m]    # knee: lower arm / upper arm
  C:  [1.7219 m, 0.6412 m]    # tie rod on the upper-arm extension behind the knee
  D:  [1.6795 m, 0.8766 m]    # upper (levelling) rod on the lower arm, by the knee
  H:  [-0.3523 m, 1.45 m]     # bow pivot on the upper arm
  E:  [-0.1371 m, 1.6248 m]   # upper rod on the bow lever
  SF: [-0.1023 m, 1.53 m]     # under the front strip (bow)
  SR: [-0.6023 m, 1.53 m]     # under the rear strip (bow)
  BC: [-0.3523 m, 1.53 m]     # bow centre between the strip seats (flexible bow: where the aerodynamic force acts)
base:
  name: base
  roof_height: {value: 3.9 m, provenance: assumed, source: "typical high-speed car: roof-level datum ~3.9 m above rail"}
  excitation: {amplitude: 0 m, frequency: 0 Hz}   # vertical car-body motion at the base; off
bodies:
  - name: lower_arm
    kind: flexible
    flexible:
      shape: frame                # the arm A-K and its short lever K-D to the levelling rod
      # planar frame: the real arm's two tubes 0.6 m apart are one tube of about the same mass in the plane
      outer_diameter: 80 mm
      wall: 3.9 mm
      members:
        - {points: [A, K]}
        - {points: [K, D]}
      material:
        name: structural steel
        youngs_modulus: {value: 210 GPa, provenance: assumed, source: "structural steel, handbook value"}
        poissons_ratio: {value: 0.3, provenance: assumed, source: "structural steel, handbook value"}
        density: {value: 7850 kg/m**3, provenance: assumed, source: "structural steel, handbook value"}
      mesh_size: 25 mm
      modes: 8
      damping_ratio: {value: 0.02, provenance: assumed, source: "structural damping of bolted and welded steel or aluminium frames, typically 1-5 %; modal, each elastic mode"}
      interfaces: [A, K, D]
  - name: upper_arm
    kind: flexible
    flexible:
      shape: frame                # the arm K-H and its extension K-C behind the knee (tie-rod eye)
      # planar frame: the real arm's two tubes 0.4 m apart are one tube of about the same mass in the plane
      outer_diameter: 90 mm
      wall: 4.95 mm
      members:
        - {points: [K, H]}
        - {points: [K, C]}
      material:
        name: aluminium alloy 6082
        youngs_modulus: {value: 70 GPa, provenance: assumed, source: "wrought aluminium alloy, handbook value"}
        poissons_ratio: {value: 0.33, provenance: assumed, source: "wrought aluminium alloy, handbook value"}
        density: {value: 2700 kg/m**3, provenance: assumed, source: "wrought aluminium alloy, handbook value"}
      mesh_size: 25 mm
      modes: 8
      damping_ratio: {value: 0.02, provenance: assumed, source: "structural damping of bolted and welded steel or aluminium frames, typically 1-5 %; modal, each elastic mode"}
      interfaces: [K, C, H]
  - name: lower_rod
    kind: flexible
    flexible:
      shape: tube
      axis: [B, C]                # from its base eye to its upper-arm eye; length: their distance
      outer_diameter: 30 mm
      wall: 1.85 mm               # 2.52 kg: the rigid file's 2.5 kg
      material:
        name: structural steel
        youngs_modulus: {value: 210 GPa, provenance: assumed, source: "structural steel, handbook value"}
        poissons_ratio: {value: 0.3, provenance: assumed, source: "structural steel, handbook value"}
        density: {value: 7850 kg/m**3, provenance: assumed, source: "structural steel, handbook value"}
      mesh_size: 20 mm
      modes: 8
      damping_ratio: {value: 0.02, provenance: assumed, source: "structural damping of bolted and welded steel or aluminium frames, typically 1-5 %; modal, each elastic mode"}
      interfaces: [B, C]
  - name: upper_rod
    kind: flexible
    flexible:
      shape: tube
      axis: [D, E]
      outer_diameter: 30 mm
      wall: 3.4 mm                # 1.51 kg: the rigid file's 1.5 kg
      material:
        name: aluminium alloy 6082
        youngs_modulus: {value: 70 GPa, provenance: assumed, source: "wrought aluminium alloy, handbook value"}
        poissons_ratio: {value: 0.33, provenance: assumed, source: "wrought aluminium alloy, handbook value"}
        density: {value: 2700 kg/m**3, provenance: assumed, source: "wrought aluminium alloy, handbook value"}
      mesh_size: 20 mm
      modes: 8
      damping_ratio: {value: 0.02, provenance: assumed, source: "structural damping of bolted and welded steel or aluminium frames, typically 1-5 %; modal, each elastic mode"}
      interfaces: [D, E]
  - name: bow
    kind: flexible
    flexible:
      shape: frame                # cross beam SR-SF carrying the strips, post to the pivot H, lever H-E
      # planar frame: the head's lateral extent (strip carriers, horns) is lumped into steel tubes in the plane
      outer_diameter: 60 mm
      wall: 6.5 mm
      members:
        - {points: [SR, BC]}
        - {points: [BC, SF]}
        - {points: [BC, H]}
        - {points: [H, E]}
      material:
        name: structural steel
        youngs_modulus: {value: 210 GPa, provenance: assumed, source: "structural steel, handbook value"}
        poissons_ratio: {value: 0.3, provenance: assumed, source: "structural steel, handbook value"}
        density: {value: 7850 kg/m**3, provenance: assumed, source: "structural steel, handbook value"}
      mesh_size: 20 mm
      modes: 8
      damping_ratio: {value: 0.02, provenance: assumed, source: "structural damping of bolted and welded steel or aluminium frames, typically 1-5 %; modal, each elastic mode"}
      interfaces: [SR, H, E, BC, SF]   # strip seat, pivot, levelling rod, aerodynamic load (BC), strip seat: the chord SR-SF is level, like the rigid bow's frame (the strips slide along its y)
joints:
  - {name: lower_arm_pivot, type: revolute, bodies: [base, lower_arm], point: A}
  - {name: tie_rod_base, type: revolute, bodies: [base, lower_rod], point: B}
  - {name: knee, type: revolute, bodies: [lower_arm, upper_arm], point: K}
  - {name: tie_rod_upper, type: revolute, bodies: [upper_arm, lower_rod], point: C}
  - {name: bow_pivot, type: revolute, bodies: [upper_arm, bow], point: H}
  - name: upper_rod_lower
    type: bushing
    bodies: [lower_arm, upper_rod]
    point: D
    stiffness: {value: 2.0e6 N/m, provenance: assumed, source: "rubber-bushed rod eye, typical radial stiffness"}
    damping: {value: 200 N*s/m, provenance: assumed, source: "rubber bushing loss, order of magnitude"}
  - name: upper_rod_bow
    type: bushing
    bodies: [upper_rod, bow]
    point: E
    stiffness: {value: 2.0e6 N/m, provenance: assumed, source: "rubber-bushed rod eye, typical radial stiffness"}
    damping: {value: 200 N*s/m, provenance: assumed, source: "rubber bushing loss, order of magnitude"}
head:
  body: bow
  strips:
    - name: front
      base_point: SF
      height: {value: 0.07 m, provenance: assumed, source: "spring-box height at mid stroke"}
      mass: {value: 1.8 kg, provenance: assumed, source: "typical carbon strip with aluminium carrier"}
      inertia: {value: 0.001 kg*m**2, provenance: assumed, source: "strip section ~0.07 m in the x-y plane"}
      length: {value: 1.2 m, provenance: assumed, source: "working length up to the horns (their polylines start at z = +-0.6 m); high-speed strips 1.0-1.2 m"}   # 3D only
      suspension:
        stiffness: {value: 3500 N/m, provenance: assumed, source: "typical HS spring box, working zone"}
        damping: {value: 25 N*s/m, provenance: assumed, source: "spring-box friction as viscous, order of magnitude"}
        travel_up: {value: 0.03 m, provenance: assumed, source: "typical +/-30 mm strip stroke"}
        travel_down: {value: 0.03 m, provenance: assumed, source: "typical +/-30 mm strip stroke"}
        stop_stiffness: {value: 1.0e5 N/m, provenance: assumed, source: "rubber stop, order of magnitude"}
    - name: rear
      base_point: SR
      height: {value: 0.07 m, provenance: assumed, source: "spring-box height at mid stroke"}
      mass: {value: 1.8 kg, provenance: assumed, source: "typical carbon strip with aluminium carrier"}
      inertia: {value: 0.001 kg*m**2, provenance: assumed, source: "strip section ~0.07 m in the x-y plane"}
      length: {value: 1.2 m, provenance: assumed, source: "working length up to the horns (their polylines start at z = +-0.6 m); high-speed strips 1.0-1.2 m"}   # 3D only
      suspension:
        stiffness: {value: 3500 N/m, provenance: assumed, source: "typical HS spring box, working zone"}
        damping: {value: 25 N*s/m, provenance: assumed, source: "spring-box friction as viscous, order of magnitude"}
        travel_up: {value: 0.03 m, provenance: assumed, source: "typical +/-30 mm strip stroke"}
        travel_down: {value: 0.03 m, provenance: assumed, source: "typical +/-30 mm strip stroke"}
        stop_stiffness: {value: 1.0e5 N/m, provenance: assumed, source: "rubber stop, order of magnitude"}
  horns:    # polylines [x, y, z lateral] on the bow: drawn in 2D and 3D; in 3D also contact geometry (bow 2.0 m across the tips, 0.30 m fall, taken straight)
    - [[-0.3523 m, 1.60 m, 0.60 m], [-0.3523 m, 1.57 m, 0.80 m], [-0.3523 m, 1.45 m, 0.95 m], [-0.3523 m, 1.30 m, 1.00 m]]
    - [[-0.3523 m, 1.60 m, -0.60 m], [-0.3523 m, 1.57 m, -0.80 m], [-0.3523 m, 1.45 m, -0.95 m], [-0.3523 m, 1.30 m, -1.00 m]]
  horn_tube:   # each horn a tube hanging below its polyline (its top surface): the contact of a turnout wire at a switch (3D only)
    radius: {value: 12 mm, provenance: assumed, source: "horn tube of 24 mm diameter, typical bow drawing; a wire must not sink into it"}
    contact:
      stiffness: {value: 5e5 N/m, provenance: assumed, source: "10x the strip's 50 kN/m: 100 N sinks a wire 0.2 mm into the 12 mm tube"}
      damping: {value: 50 N*s/m, provenance: assumed, source: "numerical damping of the penalty, as the strip's"}
      friction: {value: 0.3, provenance: secondary, source: "copper wire on a steel/aluminium horn, dry: mu 0.2-0.4 (tribology handbooks, secondary)"}
actuation:
  body: lower_arm
  joint: lower_arm_pivot
  piston_area: {value: 0.02 m**2, provenance: assumed, source: "raising cylinder / air bellows of ~160 mm effective diameter"}
  nominal_pressure: {value: 3.5 bar, provenance: assumed, source: "typical pantograph supply after the pressure regulator"}
  working_range: [1.0 m, 2.5 m]   # strip height above the roof datum over which the cam keeps the force flat
  cam_degree: 6
  base_damper:
    raising: {value: 800 N*m*s/rad, provenance: assumed, source: "typical HS base damper, softer when raising"}
    lowering: {value: 1600 N*m*s/rad, provenance: assumed, source: "typical HS base damper, harder when lowering"}
static_uplift: {value: 70 N, provenance: assumed, source: "EN 50367 AC target Fm(v) = 0.00097 v^2 + 70 N: static part, as cam design value"}
nominal_working_height: 1.4 m   # 5.3 m contact wire over a 3.9 m roof
aerodynamic:
  v2_coefficient: {value: 0.0125712 N*s**2/m**2, provenance: assumed, source: "chosen to give the EN 50367 AC target with a flat set-point"}
control:
  setpoint:      # the electronic card: pressure against train speed, interpolated
    - {speed: 0 km/h, pressure: 3.5 bar}
    - {speed: 200 km/h, pressure: 3.5 bar}
    - {speed: 320 km/h, pressure: 3.4 bar}
  pid: {kp: 1.5, ki: 6 1/s, kd: 0 s}
  pneumatic:
    time_constant: {value: 0.3 s, provenance: assumed, source: "valve + chamber first-order lag, typical pantograph pneumatics"}
    dead_volume: {value: 2.0 L, provenance: assumed, source: "cylinder dead volume and piping"}
    supply_pressure: {value: 6 bar, provenance: assumed, source: "vehicle auxiliary air after the reducer"}
    polytropic_index: {value: 1.2, provenance: assumed, source: "between isothermal (slow) and adiabatic (fast) compression"}
