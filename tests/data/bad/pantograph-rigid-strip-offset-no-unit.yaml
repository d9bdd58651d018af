# problem: a strip offset without unit
# expect: strips[head].x_offset
# command: frf
variant_of: ../../../models/pantographs/en50318-2mass.yaml
strips:
- name: head
  x_offset: 0.3
