# problem: a strip of no length
# expect: strips[head].length
# command: frf
variant_of: ../../../models/pantographs/en50318-2mass.yaml
strips:
- name: head
  length:
    value: 0 m
    provenance: assumed
    source: x
