# yaml-language-server: $schema=../catenary.schema.json
# The least a catenary file needs: a trolley line (one contact wire on its poles). Every physical
# value carries its provenance: published, secondary or assumed, and a source.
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
