# problem: a pantograph type that does not exist
# expect: type
# command: frf
variant_of: ../../../models/pantographs/en50318-2mass.yaml
type: hydraulic
