# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# The generic high-speed multibody pantograph with bushings between its strips and spring boxes
# (issue 12) on the EN 50318 reference line at 300 km/h; the same study as
# en50318-300kmh-multibody.yaml but for the pantograph file. Not a validation: the effect of the
# bushings on the contact force is compared in docs/multibody-pantograph.md.
name: EN 50318 line, multibody pantograph with strip bushings, 300 km/h
catenary: ../models/catenaries/en50318-2002.yaml
pantographs:
  - {name: multibody, model: ../models/pantographs/generic-highspeed-multibody-bushings.yaml, start: 10 m}
speed: 300 km/h
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used (EN 50318 secondary)"}
solver:
  time_step: 1 ms
  spectral_radius: 0.5
analysis:
  filter: 20 Hz
