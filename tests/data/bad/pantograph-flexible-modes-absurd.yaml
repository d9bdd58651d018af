# problem: 5 000 eigenmodes kept of one arm: a reduction bigger than the model it reduces
# expect: bodies[upper_arm].flexible.modes
# command: modes
variant_of: ../../../models/pantographs/generic-highspeed-multibody-flexible-partial.yaml
bodies:
- name: upper_arm
  flexible:
    modes: 5000
