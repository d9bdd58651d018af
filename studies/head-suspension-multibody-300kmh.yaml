# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# The multibody pantograph (spring-box heads) on the 55 m benchmark line at 300 km/h: the base of
# the multibody head-suspension comparison (head-suspension-multibody-cases.yaml), mean 157 N
# (EN 50367 AC target at 300 km/h): held by trimming the static uplift (mean_force, studies/trim.py).
name: 55 m line, multibody pantograph, 300 km/h (head-suspension studies)
catenary: ../models/catenaries/benchmark-55m.yaml
pantographs:
  - {name: multibody, model: ../models/pantographs/generic-highspeed-multibody.yaml, start: 10 m, mean_force: 157 N}
speed: 300 km/h
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used"}
solver:
  time_step: 1 ms
  spectral_radius: 0.5
analysis:
  filter: 20 Hz
outputs:
  solution_file: false
