# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# The head-suspension studies' base run: the two-strip 3-mass pantograph (mechanical head
# suspension) on the 55 m benchmark line at 300 km/h, mean force 169 N (static + aerodynamic).
# head-suspension-cases.yaml and head-suspension-optimise*.yaml change it by parameter path.
name: 55 m line, two-strip 3-mass pantograph, 300 km/h (head-suspension studies)
catenary: ../models/catenaries/benchmark-55m.yaml
pantographs:
  - {name: pantograph, model: ../models/pantographs/benchmark-3mass-two-strips-mechanical.yaml, start: 10 m}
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
