# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# Case 3 of the head-suspension study as a simulation of its own: the two-strip 3-mass pantograph
# with pneumatic head suspensions, springs 0.1 x nominal, no clearance, on the 55 m benchmark
# line at 300 km/h (mean force 169 N). The base of the head-suspension optimisations.
name: 55 m line, two-strip 3-mass pantograph, pneumatic heads (springs x0.1), 300 km/h
catenary: ../models/catenaries/benchmark-55m.yaml
pantographs:
  - {name: pantograph, model: ../models/pantographs/benchmark-3mass-two-strips-pneumatic-soft.yaml, start: 10 m}
speed: 300 km/h
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used"}
solver:
  mode: monolithic
  time_step: 1 ms
  spectral_radius: 0.5
analysis:
  filter: 20 Hz
outputs:
  solution_file: false
