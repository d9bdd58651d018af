# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# The co-simulation's three-step validation of the rigid multibody pantograph on the long
# high-speed line: pantocat validate cosim studies/highspeed-multibody-cosim-validation.yaml
# (FRFs at strips, upper arm and knee; the identified 3-mass chain; the co-simulation of the
# multibody pantograph against the chain's FE-only run over 120-520 m at 300 km/h, planar; the
# command sets the section and the start). 1 m elements: both runs share the mesh, so the
# comparison holds, at half the cost of 0.5 m (which moves sigma by 1.7 % on the EN line,
# docs/performance.md, the same for both runs).
name: high-speed line, multibody pantograph, co-simulation validation
catenary: ../models/catenaries/highspeed-25kv-60m.yaml
pantographs:
  - {name: multibody, model: ../models/pantographs/generic-highspeed-multibody.yaml, start: 10 m}
speed: 300 km/h
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used (EN 50318 secondary)"}
solver:
  mode: cosim
  time_step: 1 ms
  spectral_radius: 0.5
  element_length: 1 m
analysis:
  section: [120 m, 520 m]
  filter: 20 Hz
