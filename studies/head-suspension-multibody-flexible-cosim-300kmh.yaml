# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# The fully flexible multibody pantograph (spring-box heads;
# models/pantographs/generic-highspeed-multibody-flexible-full.yaml) on the long high-speed line
# (models/catenaries/highspeed-25kv-60m.yaml) at 300 km/h in 3D, co-simulation (FE catenary and
# MB pantograph in their own solvers), mean 157 N held by trimming the static uplift (mean_force,
# studies/trim.py): the base of the head-suspension comparison on the flexible pantograph in
# co-simulation (head-suspension-multibody-flexible-cosim-cases.yaml, docs/head-suspension.md).
# Otherwise head-suspension-multibody-flexible-300kmh.yaml (EN line, monolithic): the same start
# (150 m, 1.5 spans before the section) and the same two-span section (240-360 m, spans 5 and 6 of
# the twenty), which keeps the four runs of the sweep (two per case) affordable; 1 m elements as
# the long line's validation studies.
name: high-speed line, fully flexible multibody pantograph, 300 km/h, 3D co-simulation (head-suspension studies)
dimensions: 3
catenary: ../models/catenaries/highspeed-25kv-60m.yaml
pantographs:
  - {name: multibody, model: ../models/pantographs/generic-highspeed-multibody-flexible-full.yaml, start: 150 m, mean_force: 157 N}
speed: 300 km/h
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used (EN 50318 secondary)"}
solver:
  mode: cosim
  time_step: 1 ms
  spectral_radius: 0.5
  element_length: 1 m
analysis:
  section: [240 m, 360 m]
  filter: 20 Hz
outputs:
  solution_file: false
