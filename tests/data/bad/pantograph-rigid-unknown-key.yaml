# problem: a misspelt key
# expect: static_uplfit
# command: frf
variant_of: ../../../models/pantographs/en50318-2mass.yaml
static_uplfit:
  value: 120 N
  provenance: assumed
  source: x
