# problem: a closed valve leaking more than an open one
# expect: head_suspension.valve_leakage
# command: frf
variant_of: ../../../models/pantographs/benchmark-3mass-two-strips-pneumatic.yaml
head_suspension:
  valve_leakage:
    value: 1.5
    provenance: assumed
    source: x
