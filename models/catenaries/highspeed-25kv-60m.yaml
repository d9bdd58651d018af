# yaml-language-server: $schema=../../pantocat/schemas/catenary.schema.json
# Representative 25 kV AC high-speed simple catenary, 20 spans of 60 m (1 200 m): long enough for a
# 400 m analysis section (e.g. 360-760 m) with entry and exit spans, and two pantographs 200 m apart.
# Not a real line: a simple (no stitch wire) high-speed design in the range that public sources
# quote for 300-350 km/h lines (spans 54-65 m, CW 25-27 kN, MW 20-21 kN, system height 1.4-1.8 m,
# pre-sag 0 to span/1000). Every value carries its provenance: `secondary` where a public source
# quotes it (see the project's reference notes, lines-and-pantographs.md and en50318.md),
# `assumed` where it is a documented engineering choice.
name: Representative 25 kV high-speed simple catenary, 20 x 60 m
type: simple

spans:
  count: 20
  length: {value: 60 m, provenance: assumed, source: "inside the 54-63 m span range of high-speed simple catenaries; 60 m as the EN 50318 reference line"}
encumbrance: {value: 1.4 m, provenance: assumed, source: "high-speed system heights are 1.4-1.8 m (1.6 m Beijing-Yizhuang model, 1.80 m Bane NOR; secondary); 1.4 m taken"}
contact_wire_height: {value: 5.3 m, provenance: assumed, source: "nominal contact wire height above rail (TSI Energy 5.00-5.75 m, secondary)"}
# 3D only (dimensions: 3): zig-zag +0.3 m at the first support, then -0.3, +0.3, ...
stagger:
  contact_wire:
    alternating: {value: 0.3 m, provenance: secondary, source: "+-0.3 m on a Chinese high-speed line model (Beijing-Yizhuang) and the Bane NOR limit above 200 km/h, both secondary"}
presag:
  midspan: {value: 30 mm, provenance: assumed, source: "span/2000: inside the 0 to span/1000 used on high-speed simple catenaries; parabolic over the span"}

contact_wire:
  mass_per_length: {value: 1.08 kg/m, provenance: assumed, source: "CuMg 120 mm2 grooved contact wire (AC-120), 1.08 kg/m from its section and 8.9 t/m3"}
  tension: {value: 27 kN, provenance: secondary, source: "27 kN CW tension of a Chinese high-speed line model (Beijing-Yizhuang, secondary); top of the 20-27 kN range"}
  axial_stiffness: {value: 1.44e7 N, provenance: assumed, source: "E = 120 GPa copper alloy x 120 mm2"}
  bending_stiffness: {value: 150 N*m**2, provenance: assumed, source: "E = 120 GPa x I of a 120 mm2 grooved section (~1.25e-9 m4); the EN line's 150 mm2 wire has 195 N m2 (secondary)"}
  axial_damping: {value: 1.44e3 N*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EA"}
  bending_damping: {value: 0.015 N*m**2*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EI"}
  tensioning: {left: fixed_anchor, right: balance_weight}

messenger_wire:
  mass_per_length: {value: 1.07 kg/m, provenance: assumed, source: "bronze 120 mm2 stranded messenger (Bz II 120), ~1.07 kg/m"}
  tension: {value: 21 kN, provenance: secondary, source: "21 kN MW tension of a Chinese high-speed line model (Beijing-Yizhuang, secondary)"}
  axial_stiffness: {value: 1.2e7 N, provenance: assumed, source: "E ~ 100 GPa stranded bronze x 120 mm2"}
  bending_stiffness: {value: 131.7 N*m**2, provenance: secondary, source: "messenger EI of the EN 50318 reference model (secondary); a stranded wire's EI is small and uncertain"}
  axial_damping: {value: 1.2e3 N*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EA"}
  bending_damping: {value: 0.01317 N*m**2*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EI"}
  tensioning: {left: fixed_anchor, right: balance_weight}

droppers:
  # 9 per span, 5 m from each support, 6.25 m apart (<= 11 m, the Bane NOR limit for 160-200 km/h, secondary)
  positions: [5.0 m, 11.25 m, 17.5 m, 23.75 m, 30.0 m, 36.25 m, 42.5 m, 48.75 m, 55.0 m]
  axial_stiffness: {value: 2e5 N, provenance: secondary, source: "dropper EA of the 2015 benchmark set (secondary); zero in compression"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "no damping given"}
  mass_per_length: {value: 0.117 kg/m, provenance: secondary, source: "2015 benchmark set (secondary)"}
  clamp_mass_contact_wire: {value: 0.165 kg, provenance: secondary, source: "2015 benchmark set (secondary)"}
  clamp_mass_messenger_wire: {value: 0.195 kg, provenance: secondary, source: "2015 benchmark set (secondary)"}

messenger_supports:
  stiffness: {value: 5e4 N/m, provenance: secondary, source: "EN 50318 reference value (secondary)"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "no damping given"}
  mass: {value: 0 kg, provenance: assumed, source: "support mass not given"}
  lateral_stiffness: {value: 1e6 N/m, provenance: assumed, source: "3D only: messenger clamp on the cantilever, order of magnitude"}

steady_arms:
  stiffness: {value: 300 N/m, provenance: secondary, source: "EN 50318 reference value (secondary)"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "no damping given"}
  mass: {value: 1.0 kg, provenance: assumed, source: "vertical share of a hinged steady arm, typical 0.5-1.5 kg"}
  lateral_stiffness: {value: 1e6 N/m, provenance: assumed, source: "3D only: axial stiffness of a ~1 m registration arm and its hinge, order of magnitude"}

mesh:
  # 0.5 m as the shipped lines: sigma within 0.5 % of the mesh-converged value on the EN line
  # (docs/performance.md); the long validation runs may take 1 m in their simulation file
  element_length: 0.5 m
