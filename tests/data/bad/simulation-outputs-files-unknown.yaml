# problem: an output choice that does not exist
# expect: outputs.files
# command: run
name: bad
catenary: ../../../models/catenaries/en50318-2002.yaml
pantographs:
- name: pantograph
  model: ../../../models/pantographs/en50318-2mass.yaml
  start: 10 m
speed: 300 km/h
contact:
  stiffness:
    value: 50 kN/m
    provenance: assumed
    source: x
solver:
  time_step: 1 ms
analysis:
  filter: 20 Hz
outputs:
  files: some
