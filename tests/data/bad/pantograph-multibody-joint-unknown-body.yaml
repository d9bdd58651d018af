# problem: a joint on a body that does not exist
# expect: joints[knee].bodies
# command: frf
variant_of: ../../../models/pantographs/generic-highspeed-multibody.yaml
joints:
- name: knee
  bodies:
  - lower_arm
  - forearm
