# problem: a rod larger than its piston
# expect: head_suspension.rod_area
# command: frf
variant_of: ../../../models/pantographs/benchmark-3mass-two-strips-pneumatic.yaml
head_suspension:
  rod_area:
    value: 20 cm**2
    provenance: assumed
    source: x
