# problem: horn tips (bow 0.9 m wide) inside the strip's 1.1 m working length
# expect: horns.bow_width
# command: frf
variant_of: ../../../models/pantographs/en50318-2mass.yaml
horns:
  bow_width:
    value: 0.9 m
    provenance: assumed
    source: x
