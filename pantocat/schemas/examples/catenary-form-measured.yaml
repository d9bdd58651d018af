# yaml-language-server: $schema=../catenary.schema.json
# The contact wire as a recording car measured it (catenary-measured-profile.csv: position, height
# above the rail, stagger, in m, covering the whole line) instead of presag and stagger.
type: trolley
spans:
  count: 6
  length: {value: 30 m, provenance: assumed, source: "example"}
contact_wire:
  mass_per_length: {value: 0.96 kg/m, provenance: assumed, source: "example: Cu 107 mm2"}
  tension: {value: 10 kN, provenance: assumed, source: "example"}
  axial_stiffness: {value: 1.28e7 N, provenance: assumed, source: "example: E = 120 GPa x 107 mm2"}
  bending_stiffness: {value: 150 N*m**2, provenance: assumed, source: "example"}
  axial_damping: {value: 1.28e3 N*s, provenance: assumed, source: "example: beta = 1e-4 s on EA"}
  bending_damping: {value: 0.015 N*m**2*s, provenance: assumed, source: "example: beta = 1e-4 s on EI"}
  tensioning: {left: fixed_anchor, right: balance_weight}
steady_arms:
  stiffness: {value: 1e6 N/m, provenance: assumed, source: "example"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "example"}
  mass: {value: 0.5 kg, provenance: assumed, source: "example"}
mesh:
  element_length: 1 m
measured_profile:
  file: catenary-measured-profile.csv
  provenance: assumed
  source: "example: a made-up recording, 5 mm sag at mid-span, +-0.2 m zig-zag"
