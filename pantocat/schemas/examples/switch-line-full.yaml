# yaml-language-server: $schema=../catenary.schema.json
# A switch file with every key: a name and description, the side the turnout wire comes from and
# the length of its elements (3D only: a switch runs in 3D).
name: Example switch, turnout wire from the left
description: every key of a switch (type switch) catenary file
type: switch
line_length: 30 m
main_wire:
  model: rigid
  lateral_position: {value: 0.3 m, provenance: assumed, source: "example"}
  static_force: {value: 90 N, provenance: assumed, source: "example"}
crossing:
  position: 20 m
  horizontal_incidence: 6 deg
  vertical_incidence: 1.5 deg
  landing_height: {value: 0.15 m, provenance: assumed, source: "example"}
  side: left
turnout_wire:
  radius: {value: 6 mm, provenance: assumed, source: "example"}
  element_length: 0.25 m
  mass_per_length: {value: 1.07 kg/m, provenance: assumed, source: "example"}
  tension: {value: 12 kN, provenance: assumed, source: "example"}
  axial_stiffness: {value: 1.44e7 N, provenance: assumed, source: "example"}
  bending_stiffness: {value: 150 N*m**2, provenance: assumed, source: "example"}
  axial_damping: {value: 1.44e3 N*s, provenance: assumed, source: "example"}
  bending_damping: {value: 0.015 N*m**2*s, provenance: assumed, source: "example"}
  tensioning: {left: fixed_anchor, right: fixed_anchor}
