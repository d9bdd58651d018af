# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# The fully flexible multibody pantograph (spring-box heads;
# models/pantographs/generic-highspeed-multibody-flexible-full.yaml) on the EN 50318 reference line at
# 300 km/h in 3D, monolithic, mean 157 N held by trimming the static uplift (mean_force,
# studies/trim.py): the base of the head-suspension comparison on the flexible pantograph
# (head-suspension-multibody-flexible-cases.yaml, docs/head-suspension.md). The pantograph starts
# 90 m (1.5 spans) before the analysis section (the two central spans, 240-360 m): it starts
# settled, and the shorter run-in keeps the four runs of a sweep (two per case) affordable.
name: EN 50318 line, fully flexible multibody pantograph, 300 km/h, 3D (head-suspension studies)
dimensions: 3
catenary: ../models/catenaries/en50318-2002.yaml
pantographs:
  - {name: multibody, model: ../models/pantographs/generic-highspeed-multibody-flexible-full.yaml, start: 150 m, mean_force: 157 N}
speed: 300 km/h
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used (EN 50318 secondary)"}
solver:
  time_step: 1 ms
  spectral_radius: 0.5
analysis:
  filter: 20 Hz
outputs:
  solution_file: false
