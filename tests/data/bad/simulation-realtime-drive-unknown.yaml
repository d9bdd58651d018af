# problem: the rig loop's drive is neither force nor displacement
# expect: realtime.drive
# command: run
name: bad
catenary: ../../../models/catenaries/en50318-2002.yaml
pantographs:
- name: pantograph
  model: ../../../models/pantographs/en50318-2mass.yaml
  start: 10 m
speed: 300 km/h
solver:
  mode: fast
  time_step: 1 ms
realtime:
  rate: 1 kHz
  drive: velocity
