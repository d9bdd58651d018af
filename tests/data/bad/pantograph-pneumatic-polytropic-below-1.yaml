# problem: a polytropic index of 0.5
# expect: head_suspension.polytropic_index
# command: frf
variant_of: ../../../models/pantographs/benchmark-3mass-two-strips-pneumatic.yaml
head_suspension:
  polytropic_index:
    value: 0.5
    provenance: assumed
    source: x
