# yaml-language-server: $schema=../../../pantocat/schemas/catenary.schema.json
# A crossed switch on the EN 50318 line: the turnout track's contact wire crosses the main line's
# contact wire at 5 deg in plan, at mid-span of the sixth span (x = 330 m), 30 mm above the main wire's
# static height there, rising 0.1 deg (1.7 mm/m) along the pantograph's path. A pantograph on the main
# line meets it on its horn and passes under it at the crossing. The turnout wire is a pre-tensioned
# ANCF cable between two fixed anchors 16 m either side of the crossing (1.4 m out to the side: beyond
# the horn tips), on its chord (3D only: dimensions 3).
name: crossed switch on the EN 50318 line, turnout wire at 5 deg
type: switch
line_length: 32 m       # anchor to anchor of the turnout wire, along the track
main_wire:
  model: catenary
  catenary: ../en50318-2002.yaml
  crossing_at: 330 m    # mid-span of span 6 (supports every 60 m): where the main wire is at its softest
crossing:
  position: 16 m        # from the turnout wire's first anchor
  horizontal_incidence: 5 deg   # about a 1:12 turnout's angle (4.8 deg) at the crossing
  vertical_incidence: 0.1 deg
  landing_height: {value: 30 mm, provenance: assumed, source: "a crossed switch: the turnout wire regulated a little above the main wire at the crossing, below the main wire's uplift there at 250 km/h (59 mm without the turnout wire, this study); 55 and 60 mm were tried too (docs/railway-switch.md)"}
  side: right
turnout_wire:
  radius: {value: 6 mm, provenance: assumed, source: "AC-120 contact wire, about 12 mm across"}
  element_length: 0.125 m   # as the switch's (mesh-converged there at 30 km/h)
  mass_per_length: {value: 1.07 kg/m, provenance: secondary, source: "AC-120 Cu contact wire, 1.07 kg/m (EN 50149, secondary)"}
  tension: {value: 12 kN, provenance: assumed, source: "turnout contact wire tension, typical 10-15 kN on conventional lines"}
  axial_stiffness: {value: 1.44e7 N, provenance: assumed, source: "E = 120 GPa copper alloy x 120 mm2"}
  bending_stiffness: {value: 150 N*m**2, provenance: assumed, source: "E I of a 120 mm2 grooved wire, solid section"}
  axial_damping: {value: 1.44e3 N*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EA"}
  bending_damping: {value: 0.015 N*m**2*s, provenance: assumed, source: "stiffness-proportional, beta = 1e-4 s on EI"}
  tensioning: {left: fixed_anchor, right: fixed_anchor}
