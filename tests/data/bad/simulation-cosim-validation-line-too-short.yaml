# problem: the co-simulation's validation asks a 400 m section with two entry and two exit spans; the EN 50318 line (10 x 60 m) is 40 m too short
# expect: spans
# command: validate cosim
# names: en50318-2002.yaml
name: bad
catenary: ../../../models/catenaries/en50318-2002.yaml
pantographs:
  - {name: multibody, model: ../../../models/pantographs/generic-highspeed-multibody.yaml, start: 10 m}
speed: 300 km/h
