# yaml-language-server: $schema=../catenary.schema.json
# The other forms of a catenary's keys: the stagger of each wire, alternating or one value per
# support; spans of equal length; dropper stiffness and mass given per dropper.
type: simple
spans:
  count: 2
  length: {value: 50 m, provenance: assumed, source: "example"}
encumbrance: {value: 1.1 m, provenance: assumed, source: "example"}
stagger:                      # 3D only
  contact_wire:
    alternating: {value: 0.2 m, provenance: assumed, source: "example"}
  messenger_wire:
    at_supports: [0 m, 0 m, 0 m]
    provenance: assumed
    source: "example: the messenger above the track centre"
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
  tensioning: {left: fixed_anchor, right: balance_weight}
droppers:
  positions: [10 m, 25 m, 40 m]
  stiffness: {value: 1e5 N/m, provenance: assumed, source: "example"}
  mass: {value: 0.1 kg, provenance: assumed, source: "example"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "example"}
  clamp_mass_contact_wire: {value: 0.165 kg, provenance: assumed, source: "example"}
  clamp_mass_messenger_wire: {value: 0.195 kg, provenance: assumed, source: "example"}
presag:
  midspan: {value: 0 mm, provenance: assumed, source: "example"}
messenger_supports:
  stiffness: {value: 5e4 N/m, provenance: assumed, source: "example"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "example"}
  mass: {value: 0 kg, provenance: assumed, source: "example"}
steady_arms:
  stiffness: {value: 300 N/m, provenance: assumed, source: "example"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "example"}
  mass: {value: 1.0 kg, provenance: assumed, source: "example"}
mesh:
  element_length: 1 m
