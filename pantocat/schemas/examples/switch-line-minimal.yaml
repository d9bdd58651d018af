# yaml-language-server: $schema=../catenary.schema.json
# The least a switch file needs: the line's length, the rigid main wire, where and how the turnout
# wire crosses it, and the turnout wire's data (as a catenary's contact wire, plus its radius).
type: switch
line_length: 24 m
main_wire:
  model: rigid
  lateral_position: {value: -0.3 m, provenance: assumed, source: "example"}
  static_force: {value: 80 N, provenance: assumed, source: "example"}
crossing:
  position: 16 m
  horizontal_incidence: 7.5 deg
  vertical_incidence: 2 deg
  landing_height: {value: 0.2 m, provenance: assumed, source: "example"}
turnout_wire:
  radius: {value: 6 mm, provenance: assumed, source: "example"}
  mass_per_length: {value: 1.07 kg/m, provenance: assumed, source: "example"}
  tension: {value: 12 kN, provenance: assumed, source: "example"}
  axial_stiffness: {value: 1.44e7 N, provenance: assumed, source: "example"}
  bending_stiffness: {value: 150 N*m**2, provenance: assumed, source: "example"}
  axial_damping: {value: 1.44e3 N*s, provenance: assumed, source: "example"}
  bending_damping: {value: 0.015 N*m**2*s, provenance: assumed, source: "example"}
  tensioning: {left: fixed_anchor, right: fixed_anchor}
