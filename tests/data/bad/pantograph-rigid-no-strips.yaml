# problem: a pantograph without strips
# expect: strips
# command: frf
variant_of: ../../../models/pantographs/en50318-2mass.yaml
strips: []
