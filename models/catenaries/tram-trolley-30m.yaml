# yaml-language-server: $schema=../../pantocat/schemas/catenary.schema.json
# Single-wire trolley line of a tramway: contact wire only, hung at each pole (no messenger).
# Representative values, not a specific line.
name: Tramway trolley wire, 30 m spans
type: trolley

contact_wire_height: {value: 5.5 m, provenance: assumed, source: "typical tramway contact wire height above rail"}

spans:
  count: 8
  length: {value: 30 m, provenance: assumed, source: "typical urban tramway span"}

contact_wire:
  mass_per_length: {value: 0.96 kg/m, provenance: assumed, source: "Cu 107 mm2 grooved wire, 8.9 t/m3"}
  tension: {value: 10 kN, provenance: assumed, source: "typical tramway tension with balance weights"}
  axial_stiffness: {value: 1.28e7 N, provenance: assumed, source: "E = 120 GPa x 107 mm2"}
  bending_stiffness: {value: 150 N*m**2, provenance: assumed, source: "E I of a 107 mm2 grooved wire, order of magnitude"}
  axial_damping: {value: 1.28e3 N*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EA"}
  bending_damping: {value: 0.015 N*m**2*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EI"}
  tensioning: {left: fixed_anchor, right: balance_weight}

steady_arms:   # the suspension at each pole (pull-off / cross-span clamp)
  stiffness: {value: 1e6 N/m, provenance: assumed, source: "stiff cross-span suspension"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "no damping given"}
  mass: {value: 0.5 kg, provenance: assumed, source: "suspension clamp"}

mesh:
  element_length: 1 m
