# problem: the fast solver with a multibody pantograph
# expect: solver.mode
# command: run
name: bad
catenary: ../../../models/catenaries/en50318-2002.yaml
pantographs:
- name: pantograph
  model: ../../../models/pantographs/generic-highspeed-multibody.yaml
  start: 10 m
speed: 300 km/h
contact:
  stiffness:
    value: 50 kN/m
    provenance: assumed
    source: x
solver:
  time_step: 1 ms
  mode: fast
analysis:
  filter: 20 Hz
