# problem: a reduced body with no modes
# expect: bodies[upper_arm].flexible.modes
# command: modes
variant_of: ../../../models/pantographs/generic-highspeed-multibody-flexible-partial.yaml
bodies:
- name: upper_arm
  flexible:
    modes: 0
