# problem: a Poisson ratio of 0.6
# expect: bodies[upper_arm].flexible.material.poissons_ratio
# command: modes
variant_of: ../../../models/pantographs/generic-highspeed-multibody-flexible-partial.yaml
bodies:
- name: upper_arm
  flexible:
    material:
      poissons_ratio:
        value: 0.6
        provenance: assumed
        source: x
