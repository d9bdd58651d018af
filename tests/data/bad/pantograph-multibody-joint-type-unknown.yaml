# problem: a joint type that does not exist
# expect: joints[knee].type
# command: frf
variant_of: ../../../models/pantographs/generic-highspeed-multibody.yaml
joints:
- name: knee
  type: ball
