# problem: a force without unit
# expect: static_uplift
# command: frf
variant_of: ../../../models/pantographs/en50318-2mass.yaml
static_uplift:
  value: 120
  provenance: assumed
  source: x
