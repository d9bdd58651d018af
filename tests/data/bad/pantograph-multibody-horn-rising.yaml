# problem: a horn whose tip is higher than its root: it catches the wire instead of guiding it
# expect: head.horns[1]
# command: frf
variant_of: ../../../models/pantographs/generic-highspeed-multibody.yaml
head:
  horns:
  - [[-0.3523 m, 1.60 m, 0.60 m], [-0.3523 m, 1.57 m, 0.80 m], [-0.3523 m, 1.45 m, 0.95 m], [-0.3523 m, 1.30 m, 1.00 m]]
  - [[-0.3523 m, 1.60 m, -0.60 m], [-0.3523 m, 1.65 m, -0.80 m], [-0.3523 m, 1.70 m, -0.95 m], [-0.3523 m, 1.75 m, -1.00 m]]
