# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# The co-simulation's three-step validation of the fully flexible multibody pantograph (every
# linkage body a Craig-Bampton frame or tube: models/pantographs/generic-highspeed-multibody-flexible-full.yaml)
# on the long high-speed line: pantocat validate cosim studies/highspeed-multibody-flexible-cosim-validation.yaml
# (FRFs at strips, upper arm and knee; the identified 3-mass chain; the co-simulation of the
# flexible pantograph against the chain's FE-only run over 120-520 m at 300 km/h; the command sets
# the section and the start). In 3D: flexible bodies need the 3D pantograph. Otherwise
# highspeed-multibody-cosim-validation.yaml (the rigid pantograph), 1 m elements as there.
name: high-speed line, fully flexible multibody pantograph, co-simulation validation, 3D
dimensions: 3
catenary: ../models/catenaries/highspeed-25kv-60m.yaml
pantographs:
  - {name: multibody, model: ../models/pantographs/generic-highspeed-multibody-flexible-full.yaml, start: 10 m}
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
outputs:
  solution_file: false
