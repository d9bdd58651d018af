# problem: the co-simulation's validation drives the knee, but the pantograph file names no joint 'knee' (it calls it 'elbow')
# expect: joints
# command: validate cosim
# names: multibody-no-knee.yaml
name: bad
catenary: ../../../models/catenaries/highspeed-25kv-60m.yaml
pantographs:
  - {name: multibody, model: cosim/multibody-no-knee.yaml, start: 10 m}
speed: 300 km/h
