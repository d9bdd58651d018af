# yaml-language-server: $schema=../../../pantocat/schemas/catenary.schema.json
# A railway switch: the turnout track's contact wire comes in from the right of the pantograph at
# 7.5 deg in plan and 2 deg in elevation (rising towards the crossing), over a main contact wire taken
# as a straight rigid wire 0.31 m left of the bow's centre, holding the bow at 80 N. The turnout wire
# is a pre-tensioned ANCF cable between two fixed anchors (3D only: dimensions 3).
name: switch, turnout wire at 7.5 deg / 2 deg
type: switch
line_length: 24 m       # anchor to anchor of the turnout wire, along the track
main_wire:
  model: rigid
  lateral_position: {value: -0.31 m, provenance: assumed, source: "main wire over the bow in the issue's switch case (users' study)"}
  static_force: {value: 80 N, provenance: assumed, source: "static contact force at standstill of the users' switch study"}
crossing:
  position: 16 m        # x of the crossing in plan, from the turnout wire's first anchor
  horizontal_incidence: 7.5 deg
  vertical_incidence: 2 deg
  landing_height: {value: 0.20 m, provenance: assumed, source: "turnout wire above the main wire at the crossing; non-crossing switches: 60-80 mm higher in the first contact zone (secondary), here the chord before the horn lifts it"}
  side: right
turnout_wire:
  radius: {value: 6 mm, provenance: assumed, source: "AC-120 contact wire, about 12 mm across"}
  element_length: 0.125 m   # mesh-converged: peak horn force 76.8 N at 0.5 m, 65.1 at 0.25, 64.8 at 0.125, 64.9 at 0.0625 m (the wire's impact on the horn is a wave on the string)
  mass_per_length: {value: 1.07 kg/m, provenance: secondary, source: "AC-120 Cu contact wire, 1.07 kg/m (EN 50149, secondary)"}
  tension: {value: 12 kN, provenance: assumed, source: "turnout contact wire tension, typical 10-15 kN on conventional lines"}
  axial_stiffness: {value: 1.44e7 N, provenance: assumed, source: "E = 120 GPa copper alloy x 120 mm2"}
  bending_stiffness: {value: 150 N*m**2, provenance: assumed, source: "E I of a 120 mm2 grooved wire, solid section"}
  axial_damping: {value: 1.44e3 N*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EA"}
  bending_damping: {value: 0.015 N*m**2*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EI"}
  tensioning: {left: fixed_anchor, right: fixed_anchor}
