# problem: a horn drawn back and forth across the bow (z 0.6, 0.9, 0.7, 1.0 m)
# expect: head.horns[0]
# command: frf
variant_of: ../../../models/pantographs/generic-highspeed-multibody.yaml
head:
  horns:
  - [[-0.3523 m, 1.60 m, 0.60 m], [-0.3523 m, 1.57 m, 0.90 m], [-0.3523 m, 1.45 m, 0.70 m], [-0.3523 m, 1.30 m, 1.00 m]]
  - [[-0.3523 m, 1.60 m, -0.60 m], [-0.3523 m, 1.57 m, -0.80 m], [-0.3523 m, 1.45 m, -0.95 m], [-0.3523 m, 1.30 m, -1.00 m]]
