# problem: a negative supply pressure
# expect: head_suspension.supply_pressure
# command: frf
variant_of: ../../../models/pantographs/benchmark-3mass-two-strips-pneumatic.yaml
head_suspension:
  supply_pressure:
    value: -136 kPa
    provenance: assumed
    source: x
