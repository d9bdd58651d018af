# yaml-language-server: $schema=../../../pantocat/schemas/catenary.schema.json
# The example line of docs/own-line.md: a 25 kV simple catenary as read off its drawings (a made-up
# line with typical values, not a real one: every value is 'assumed', its source the drawing sheet
# it would come from).
name: Example line, 4 spans of 54 m (docs/own-line.md)
type: simple
spans:
  lengths: [54 m, 54 m, 54 m, 54 m]          # layout plan, sheet 1: pole to pole
encumbrance: {value: 1.4 m, provenance: assumed, source: "cantilever drawing, sheet 3: system height at the support"}
contact_wire_height: {value: 5.3 m, provenance: assumed, source: "layout plan, sheet 1: contact wire height"}
stagger:                                       # 3D only
  contact_wire:
    alternating: {value: 0.25 m, provenance: assumed, source: "layout plan, sheet 1: stagger +-250 mm"}
contact_wire:                                  # wire schedule, sheet 2: CuAg 120 mm2
  mass_per_length: {value: 1.07 kg/m, provenance: assumed, source: "wire schedule, sheet 2 (manufacturer's data sheet)"}
  tension: {value: 15 kN, provenance: assumed, source: "tensioning schedule, sheet 4"}
  axial_stiffness: {value: 1.44e7 N, provenance: assumed, source: "E = 120 GPa x 120 mm2"}
  bending_stiffness: {value: 150 N*m**2, provenance: assumed, source: "order of magnitude for a 120 mm2 grooved wire"}
  axial_damping: {value: 1.44e3 N*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EA"}
  bending_damping: {value: 0.015 N*m**2*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EI"}
  tensioning: {left: balance_weight, right: balance_weight}
messenger_wire:                                # wire schedule, sheet 2: Bz II 70 mm2
  mass_per_length: {value: 0.62 kg/m, provenance: assumed, source: "wire schedule, sheet 2"}
  tension: {value: 15 kN, provenance: assumed, source: "tensioning schedule, sheet 4"}
  axial_stiffness: {value: 7.7e6 N, provenance: assumed, source: "E = 110 GPa x 70 mm2"}
  bending_stiffness: {value: 100 N*m**2, provenance: assumed, source: "order of magnitude for a stranded 70 mm2 wire"}
  axial_damping: {value: 770 N*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EA"}
  bending_damping: {value: 0.01 N*m**2*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EI"}
  tensioning: {left: balance_weight, right: balance_weight}
droppers:                                      # dropper schedule, sheet 5
  positions: [4.5 m, 13.5 m, 22.5 m, 31.5 m, 40.5 m, 49.5 m]
  stiffness: {value: 1e5 N/m, provenance: assumed, source: "dropper schedule, sheet 5 (bronze dropper, tension only)"}
  mass: {value: 0.15 kg, provenance: assumed, source: "dropper schedule, sheet 5"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "not given"}
  clamp_mass_contact_wire: {value: 0.165 kg, provenance: assumed, source: "fittings catalogue"}
  clamp_mass_messenger_wire: {value: 0.195 kg, provenance: assumed, source: "fittings catalogue"}
presag:
  midspan: {value: 54 mm, provenance: assumed, source: "dropper schedule, sheet 5: pre-sag 1/1000 of the span"}
messenger_supports:
  stiffness: {value: 5e4 N/m, provenance: assumed, source: "cantilever, order of magnitude"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "not given"}
  mass: {value: 0 kg, provenance: assumed, source: "not given"}
steady_arms:
  stiffness: {value: 300 N/m, provenance: assumed, source: "steady arm, order of magnitude"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "not given"}
  mass: {value: 1.0 kg, provenance: assumed, source: "fittings catalogue: vertical share of the steady arm"}
mesh:
  element_length: 0.5 m
