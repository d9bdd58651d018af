# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# Two identical 3-mass pantographs raised 200 m apart at 300 km/h on the 55 m benchmark line.
name: 55 m line, two pantographs 200 m apart, 300 km/h
catenary: ../models/catenaries/benchmark-55m.yaml
pantographs:
  - {name: leading, model: ../models/pantographs/benchmark-3mass.yaml, start: 210 m}
  - {name: trailing, model: ../models/pantographs/benchmark-3mass.yaml, start: 10 m}
speed: 300 km/h
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used"}
solver:
  mode: monolithic
  time_step: 1 ms
  spectral_radius: 0.5
analysis:
  filter: 20 Hz
