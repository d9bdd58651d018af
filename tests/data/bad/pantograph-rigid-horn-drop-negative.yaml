# problem: horns that rise above the strip
# expect: horns.drop
# command: frf
variant_of: ../../../models/pantographs/en50318-2mass.yaml
horns:
  drop:
    value: -0.2 m
    provenance: assumed
    source: x
