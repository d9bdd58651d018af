# problem: a head suspension type that does not exist
# expect: head_suspension.type
# command: frf
variant_of: ../../../models/pantographs/benchmark-3mass-two-strips-pneumatic.yaml
head_suspension:
  type: hydraulic
