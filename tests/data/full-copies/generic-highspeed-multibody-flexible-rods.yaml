# Generic high-speed single-arm pantograph, multibody, with the two rods flexible (issue 12).
# The same linkage as generic-highspeed-multibody.yaml (its header explains the geometry); the
# lower (tie) rod and the upper (levelling) rod are Craig-Bampton bodies meshed from their tube
# geometry, so their mass and inertia follow from the tubes (2.70 kg and 0.94 kg here against
# 2.5 kg and 1.5 kg of the rigid file, whose figures include the rod eyes). Not a real product:
# every value is representative and labelled `assumed`.
# Flexible bodies need the 3D pantograph (dimensions: 3): a planar run of this file is refused.
# `pantocat modes` computes the rods' reduced models.
name: Generic high-speed single-arm pantograph, flexible rods (multibody)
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
base:
  name: base
  roof_height: {value: 3.9 m, provenance: assumed, source: "typical high-speed car: roof-level datum ~3.9 m above rail"}
  excitation: {amplitude: 0 m, frequency: 0 Hz}   # vertical car-body motion at the base; off
bodies:
  - name: lower_arm
    mass: {value: 14 kg, provenance: assumed, source: "typical single-arm HS pantograph lower arm, steel tube 1.8 m"}
    inertia: {value: 3.8 kg*m**2, provenance: assumed, source: "slender bar m L^2/12"}
    centre_of_mass: [0.8157 m, 0.3804 m]
    width: 0.6 m   # across the track, 3D drawing only (a frame of two tubes)
  - name: upper_arm
    mass: {value: 8 kg, provenance: assumed, source: "typical HS pantograph aluminium upper arm, 2.1 m"}
    inertia: {value: 2.9 kg*m**2, provenance: assumed, source: "slender bar m L^2/12"}
    centre_of_mass: [0.6396 m, 1.1054 m]
    width: 0.4 m   # 3D drawing only
  - name: lower_rod
    kind: flexible
    flexible:
      shape: tube
      axis: [B, C]                # from its base eye to its upper-arm eye; length: their distance
      outer_diameter: 30 mm
      wall: 2 mm
      material:
        name: structural steel
        youngs_modulus: {value: 210 GPa, provenance: assumed, source: "structural steel, handbook value"}
        poissons_ratio: {value: 0.3, provenance: assumed, source: "structural steel, handbook value"}
        density: {value: 7850 kg/m**3, provenance: assumed, source: "structural steel, handbook value"}
      mesh_size: 20 mm
      modes: 8
      interfaces: [B, C]
  - name: upper_rod
    kind: flexible
    flexible:
      shape: tube
      axis: [D, E]
      outer_diameter: 25 mm
      wall: 2.5 mm
      material:
        name: aluminium alloy 6082
        youngs_modulus: {value: 70 GPa, provenance: assumed, source: "wrought aluminium alloy, handbook value"}
        poissons_ratio: {value: 0.33, provenance: assumed, source: "wrought aluminium alloy, handbook value"}
        density: {value: 2700 kg/m**3, provenance: assumed, source: "wrought aluminium alloy, handbook value"}
      mesh_size: 20 mm
      modes: 8
      interfaces: [D, E]
  - name: bow
    mass: {value: 6 kg, provenance: assumed, source: "typical HS head frame with horns, strips excluded"}
    inertia: {value: 1.4 kg*m**2, provenance: assumed, source: "1.7 m bow, m L^2/12"}
    centre_of_mass: [-0.3523 m, 1.5 m]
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
