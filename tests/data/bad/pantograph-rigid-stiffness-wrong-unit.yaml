# problem: a stiffness in N
# expect: masses[head].stiffness
# command: frf
variant_of: ../../../models/pantographs/en50318-2mass.yaml
masses:
- name: head
  stiffness:
    value: 4200 N
    provenance: assumed
    source: x
