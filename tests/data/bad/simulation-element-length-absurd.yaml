# problem: 1 mm ANCF elements: millions of coordinates (the cost guard)
# expect: solver.element_length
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
  element_length: 1 mm
analysis:
  filter: 20 Hz
