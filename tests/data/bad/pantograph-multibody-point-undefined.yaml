# problem: a joint at a point not defined
# expect: joints[knee].point
# command: frf
variant_of: ../../../models/pantographs/generic-highspeed-multibody.yaml
joints:
- name: knee
  point: Z
