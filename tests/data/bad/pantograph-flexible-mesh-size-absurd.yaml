# problem: a 0.1 mm mesh on a 2 m arm: billions of tetrahedra
# expect: bodies[upper_arm].flexible.mesh_size
# command: modes
variant_of: ../../../models/pantographs/generic-highspeed-multibody-flexible-partial.yaml
bodies:
- name: upper_arm
  flexible:
    mesh_size: 0.1 mm
