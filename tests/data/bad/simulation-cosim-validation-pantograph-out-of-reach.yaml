# problem: the co-simulation's MB side cannot build the pantograph: on a 1 m roof its linkage cannot reach the 5.3 m contact wire
# expect: actuation.working_range
# command: validate cosim
# names: multibody-roof-1m.yaml
name: bad
catenary: ../../../models/catenaries/highspeed-25kv-60m.yaml
pantographs:
  - {name: multibody, model: cosim/multibody-roof-1m.yaml, start: 10 m}
speed: 300 km/h
