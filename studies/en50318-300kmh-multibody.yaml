# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# The generic high-speed multibody pantograph on the EN 50318 reference line at 300 km/h.
# Not a validation (this is not the EN reference pantograph): its statistics are compared with
# the lumped models' in docs/multibody-pantograph.md.
name: EN 50318 line, multibody pantograph, 300 km/h
catenary: ../models/catenaries/en50318-2002.yaml
pantographs:
  - {name: multibody, model: ../models/pantographs/generic-highspeed-multibody.yaml, start: 10 m}
speed: 300 km/h
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used (EN 50318 secondary)"}
solver:
  time_step: 1 ms
  spectral_radius: 0.5
analysis:
  filter: 20 Hz
