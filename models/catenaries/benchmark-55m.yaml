# yaml-language-server: $schema=../../pantocat/schemas/catenary.schema.json
# 55 m-span simple catenary often quoted for the 2015 international benchmark (10 spans).
# No acceptance ranges are available to us for this set: it serves multi-pantograph runs,
# performance work and studies, not pass/fail validation.
name: Benchmark 55 m simple catenary
type: simple

spans:
  count: 10
  length: {value: 55 m, provenance: secondary, source: "2015 benchmark set as quoted in public sources"}
encumbrance: {value: 1.2 m, provenance: secondary, source: "2015 benchmark set (secondary)"}
contact_wire_height: {value: 5.3 m, provenance: assumed, source: "nominal contact wire height above rail (EN 50119 range 5.0-5.75 m)"}
stagger: {value: 0.2 m, provenance: assumed, source: "3D only (dimensions: 3): alternating +-0.2 m, both wires; not given by the benchmark"}
presag:
  at_droppers: [0 mm, 24 mm, 41 mm, 52 mm, 55 mm, 52 mm, 41 mm, 24 mm, 0 mm]
  provenance: secondary
  source: "2015 benchmark set (secondary)"

contact_wire:
  mass_per_length: {value: 1.35 kg/m, provenance: secondary, source: "2015 benchmark set (secondary)"}
  tension: {value: 22 kN, provenance: secondary, source: "2015 benchmark set quotes 20-22 kN; 22 kN taken"}
  axial_stiffness: {value: 1.2e7 N, provenance: assumed, source: "E = 120 GPa copper alloy x 100 mm2"}
  bending_stiffness: {value: 195 N*m**2, provenance: secondary, source: "2015 benchmark set (secondary)"}
  axial_damping: {value: 1.2e3 N*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EA"}
  bending_damping: {value: 0.0195 N*m**2*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EI"}
  tensioning: {left: fixed_anchor, right: balance_weight}

messenger_wire:
  mass_per_length: {value: 1.08 kg/m, provenance: secondary, source: "2015 benchmark set (secondary)"}
  tension: {value: 16 kN, provenance: secondary, source: "2015 benchmark set (secondary)"}
  axial_stiffness: {value: 8.4e6 N, provenance: assumed, source: "E = 120 GPa copper alloy x 70 mm2"}
  bending_stiffness: {value: 131.7 N*m**2, provenance: secondary, source: "2015 benchmark set (secondary)"}
  axial_damping: {value: 840 N*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EA"}
  bending_damping: {value: 0.01317 N*m**2*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EI"}
  tensioning: {left: fixed_anchor, right: balance_weight}

droppers:
  positions: [4.5 m, 10.25 m, 16.0 m, 21.75 m, 27.5 m, 33.25 m, 39.0 m, 44.75 m, 50.5 m]
  axial_stiffness: {value: 2e5 N, provenance: secondary, source: "dropper EA, 2015 benchmark set (secondary)"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "no damping given"}
  mass_per_length: {value: 0.117 kg/m, provenance: secondary, source: "2015 benchmark set (secondary)"}
  clamp_mass_contact_wire: {value: 0.165 kg, provenance: secondary, source: "2015 benchmark set (secondary)"}
  clamp_mass_messenger_wire: {value: 0.195 kg, provenance: secondary, source: "2015 benchmark set (secondary)"}

messenger_supports:
  stiffness: {value: 5e4 N/m, provenance: assumed, source: "not given for this set; EN 50318 reference value"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "no damping given"}
  mass: {value: 0 kg, provenance: assumed, source: "not given"}

steady_arms:
  stiffness: {value: 300 N/m, provenance: assumed, source: "not given for this set; EN 50318 reference value"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "no damping given"}
  mass: {value: 1.0 kg, provenance: assumed, source: "vertical share of a hinged steady arm, typical 0.5-1.5 kg"}

mesh:
  # 0.5 m: sigma within 0.5 % of the mesh-converged value (docs/performance.md, accuracy study);
  # 1 m elements give +1.7 % and a time-step response that does not settle
  element_length: 0.5 m
