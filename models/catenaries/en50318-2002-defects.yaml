# yaml-language-server: $schema=../../pantocat/schemas/catenary.schema.json
# The EN 50318:2002 reference catenary (en50318-2002.yaml, copied: catenary files have no
# variant_of) with two defects in its central spans: a hard spot and a broken dropper (docs/defects.md).
# EN 50318:2002 reference catenary, candidate model (2D, simple catenary, 10 spans of 60 m).
# The standard's text is not available to us; values come from public secondary sources that
# agree with each other (see ../../shared/reference/en50318.md in the project workspace).
name: EN 50318:2002 reference catenary with a hard spot and a broken dropper
type: simple            # simple (messenger + contact wire + droppers) | trolley (contact wire only)

spans:
  count: 10
  length: {value: 60 m, provenance: secondary, source: "EN 50318:2002 reference model as quoted in two public codes"}
encumbrance: {value: 1.2 m, provenance: assumed, source: "not given by the secondary sources; typical system height"}
contact_wire_height: {value: 5.3 m, provenance: assumed, source: "nominal contact wire height above rail (EN 50119 range 5.0-5.75 m)"}
# 3D only (dimensions: 3): zig-zag +0.2 m at the first support, then -0.2, +0.2, ...; both wires
stagger:
  contact_wire:
    alternating: {value: 0.2 m, provenance: assumed, source: "not in the EN 50318 secondary sources; +-200 mm on straight track is common practice (Indian Railways, secondary; Bane NOR <= 300 mm above 200 km/h)"}
presag:
  midspan: {value: 0 mm, provenance: secondary, source: "reference model has no pre-sag"}

contact_wire:
  mass_per_length: {value: 1.35 kg/m, provenance: secondary, source: "EN 50318 reference model (secondary)"}
  tension: {value: 20 kN, provenance: secondary, source: "EN 50318 reference model (secondary)"}
  axial_stiffness: {value: 1.2e7 N, provenance: assumed, source: "E = 120 GPa copper alloy x 100 mm2"}
  bending_stiffness: {value: 195 N*m**2, provenance: secondary, source: "EN 50318 reference model (secondary)"}
  axial_damping: {value: 1.2e3 N*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EA"}
  bending_damping: {value: 0.0195 N*m**2*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EI"}
  tensioning: {left: fixed_anchor, right: balance_weight}

messenger_wire:
  mass_per_length: {value: 1.07 kg/m, provenance: secondary, source: "EN 50318 reference model (secondary)"}
  tension: {value: 16 kN, provenance: secondary, source: "EN 50318 reference model (secondary)"}
  axial_stiffness: {value: 8.4e6 N, provenance: assumed, source: "E = 120 GPa copper alloy x 70 mm2"}
  bending_stiffness: {value: 131.7 N*m**2, provenance: secondary, source: "EN 50318 reference model (secondary)"}
  axial_damping: {value: 840 N*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EA"}
  bending_damping: {value: 0.01317 N*m**2*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EI"}
  tensioning: {left: fixed_anchor, right: balance_weight}

droppers:
  positions: [5.0 m, 10.5 m, 17.0 m, 23.5 m, 30.0 m, 36.5 m, 43.0 m, 49.5 m, 55.0 m]
  stiffness: {value: 1e5 N/m, provenance: secondary, source: "EN 50318 reference model (secondary); zero in compression"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "no damping given"}
  mass: {value: 0.1 kg, provenance: assumed, source: "about 0.117 kg/m x 0.9 m, as the 55 m set's droppers"}
  clamp_mass_contact_wire: {value: 0.165 kg, provenance: assumed, source: "CW clamp of the 55 m benchmark set"}
  clamp_mass_messenger_wire: {value: 0.195 kg, provenance: assumed, source: "MW clamp of the 55 m benchmark set"}

messenger_supports:
  stiffness: {value: 5e4 N/m, provenance: secondary, source: "EN 50318 reference model (secondary)"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "no damping given"}
  mass: {value: 0 kg, provenance: assumed, source: "support mass not given"}
  lateral_stiffness: {value: 1e6 N/m, provenance: assumed, source: "3D only: messenger clamp on the cantilever, order of magnitude"}

steady_arms:
  stiffness: {value: 300 N/m, provenance: secondary, source: "EN 50318 reference model (secondary)"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "no damping given"}
  mass: {value: 1.0 kg, provenance: assumed, source: "vertical share of a hinged steady arm, typical 0.5-1.5 kg"}
  lateral_stiffness: {value: 1e6 N/m, provenance: assumed, source: "3D only: axial stiffness of a ~1 m registration arm and its hinge, order of magnitude"}

mesh:
  # 0.5 m: sigma within 0.5 % of the mesh-converged value (docs/performance.md, accuracy study);
  # 1 m elements give +1.7 % and a time-step response that does not settle
  element_length: 0.5 m

# The line as installed deviates from its design: the form-finding finds the design's dropper
# lengths and preloads, then these defects act on it (docs/defects.md).
defects:
  - type: point_mass
    description: hard spot, e.g. a splice or a heavy clamp, mid-way between droppers 3 and 4 of span 6
    position: 313.75 m
    mass: {value: 5 kg, provenance: assumed, source: "an example size of a hard spot, not a measured component"}
  - type: dropper_missing
    description: broken dropper, the central one of span 5 (x = 270 m)
    span: 5
    dropper: 5
