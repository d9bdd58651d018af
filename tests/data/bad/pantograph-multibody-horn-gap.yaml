# problem: a horn drawn from 0.75 m out while the 1.2 m strips end at 0.6 m: a 150 mm gap a wire falls into
# expect: head.horns[0]
# command: frf
variant_of: ../../../models/pantographs/generic-highspeed-multibody.yaml
head:
  horns:
  - [[-0.3523 m, 1.60 m, 0.75 m], [-0.3523 m, 1.57 m, 0.85 m], [-0.3523 m, 1.45 m, 0.95 m], [-0.3523 m, 1.30 m, 1.00 m]]
  - [[-0.3523 m, 1.60 m, -0.60 m], [-0.3523 m, 1.57 m, -0.80 m], [-0.3523 m, 1.45 m, -0.95 m], [-0.3523 m, 1.30 m, -1.00 m]]
