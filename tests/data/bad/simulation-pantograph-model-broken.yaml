# problem: a simulation whose pantograph file has a negative mass
# expect: masses[head].mass
# command: run
# names: pantograph-rigid-mass-negative.yaml
name: bad
catenary: ../../../models/catenaries/en50318-2002.yaml
pantographs:
- name: pantograph
  model: pantograph-rigid-mass-negative.yaml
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
