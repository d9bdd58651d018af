# problem: a 0.5 us step: millions of steps (the cost guard)
# expect: solver.time_step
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
  time_step: 0.5 us
analysis:
  filter: 20 Hz
