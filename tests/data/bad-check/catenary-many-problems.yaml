# four problems at once: an unknown key, a type not allowed, a missing section, a wire without its tension
type: suspended
spans:
  count: 4
  length: {value: 50 m, provenance: assumed, source: "test"}
colour: red
contact_wire:
  mass_per_length: {value: 1.35 kg/m, provenance: assumed, source: "test"}
  axial_stiffness: {value: 1.2e7 N, provenance: assumed, source: "test"}
  bending_stiffness: {value: 195 N*m**2, provenance: assumed, source: "test"}
  axial_damping: {value: 1.2e3 N*s, provenance: assumed, source: "test"}
  bending_damping: {value: 0.0195 N*m**2*s, provenance: assumed, source: "test"}
  tensioning: {left: fixed_anchor, right: balance_weight}
mesh:
  element_length: 1 m
