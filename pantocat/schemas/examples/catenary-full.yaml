# yaml-language-server: $schema=../catenary.schema.json
# A simple catenary with every key: spans of their own lengths, droppers per span given by EA and
# mass per length, pre-sag at each dropper, stagger per support (3D), lateral holds (3D).
name: Example simple catenary, three spans
description: every key of a catenary file
type: simple
spans:
  lengths: [50 m, 55 m, 50 m]
encumbrance: {value: 1.1 m, provenance: assumed, source: "example"}
contact_wire_height: {value: 5.3 m, provenance: assumed, source: "example"}
stagger:                      # 3D only
  contact_wire:
    at_supports: [0.2 m, -0.2 m, 0.2 m, -0.2 m]
    provenance: assumed
    source: "example: zig-zag of +-200 mm"
  messenger_wire:
    alternating: {value: 0.1 m, provenance: assumed, source: "example"}
contact_wire:
  mass_per_length: {value: 1.35 kg/m, provenance: assumed, source: "example"}
  tension: {value: 20 kN, provenance: assumed, source: "example"}
  axial_stiffness: {value: 1.2e7 N, provenance: assumed, source: "example"}
  bending_stiffness: {value: 195 N*m**2, provenance: assumed, source: "example"}
  axial_damping: {value: 1.2e3 N*s, provenance: assumed, source: "example"}
  bending_damping: {value: 0.0195 N*m**2*s, provenance: assumed, source: "example"}
  tensioning: {left: fixed_anchor, right: balance_weight}
messenger_wire:
  mass_per_length: {value: 1.07 kg/m, provenance: assumed, source: "example"}
  tension: {value: 16 kN, provenance: assumed, source: "example"}
  axial_stiffness: {value: 8.4e6 N, provenance: assumed, source: "example"}
  bending_stiffness: {value: 131.7 N*m**2, provenance: assumed, source: "example"}
  axial_damping: {value: 840 N*s, provenance: assumed, source: "example"}
  bending_damping: {value: 0.01317 N*m**2*s, provenance: assumed, source: "example"}
  tensioning: {left: balance_weight, right: balance_weight}
droppers:
  positions_per_span:
    - [5 m, 25 m, 45 m]
    - [5 m, 27.5 m, 50 m]
    - [5 m, 25 m, 45 m]
  axial_stiffness: {value: 2e5 N, provenance: assumed, source: "example: EA of a bronze dropper"}
  mass_per_length: {value: 0.117 kg/m, provenance: assumed, source: "example"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "example"}
  clamp_mass_contact_wire: {value: 0.165 kg, provenance: assumed, source: "example"}
  clamp_mass_messenger_wire: {value: 0.195 kg, provenance: assumed, source: "example"}
presag:
  at_droppers: [0 mm, 20 mm, 0 mm]
  provenance: assumed
  source: "example: 20 mm at mid-span"
messenger_supports:
  stiffness: {value: 5e4 N/m, provenance: assumed, source: "example"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "example"}
  mass: {value: 0 kg, provenance: assumed, source: "example"}
  lateral_stiffness: {value: 1e6 N/m, provenance: assumed, source: "example"}
steady_arms:
  stiffness: {value: 300 N/m, provenance: assumed, source: "example"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "example"}
  mass: {value: 1.0 kg, provenance: assumed, source: "example"}
  lateral_stiffness: {value: 1e6 N/m, provenance: assumed, source: "example"}
mesh:
  element_length: 0.5 m
  support_grading: 0.1 m
gravity: 9.81 m/s**2
largest_stagger: {value: 0.4 m, provenance: assumed, source: "example: a plausibility limit raised for a special line"}
defects:                      # deviations of the real line from its design (docs/defects.md)
  - type: point_mass
    description: a hard spot, e.g. a splice
    position: 80 m
    mass: {value: 5 kg, provenance: assumed, source: "example"}
    bending_stiffness: {value: 400 N*m**2, provenance: assumed, source: "example"}
    length: 0.4 m
  - {type: dropper_missing, span: 2, dropper: 2}
  - type: dropper_length
    span: 1
    dropper: 2
    error: {value: -20 mm, provenance: assumed, source: "example"}
  - type: wear
    start: 100 m
    end: 110 m
    remaining_section: {value: 0.8, provenance: assumed, source: "example"}
  - type: steady_arm
    support: 2
    error: {value: 20 mm, provenance: assumed, source: "example"}
    stiffness: {value: 600 N/m, provenance: assumed, source: "example"}
  - type: stagger_error
    support: 3
    error: {value: 50 mm, provenance: assumed, source: "example"}
  - type: height_step
    position: 30 m
    angle: {value: 0.01 rad, provenance: assumed, source: "example"}
