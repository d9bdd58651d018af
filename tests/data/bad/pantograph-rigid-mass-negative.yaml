# problem: a head of negative mass
# expect: masses[head].mass
# command: frf
variant_of: ../../../models/pantographs/en50318-2mass.yaml
masses:
- name: head
  mass:
    value: -7.2 kg
    provenance: assumed
    source: x
