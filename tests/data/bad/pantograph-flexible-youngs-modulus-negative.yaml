# problem: a negative Young's modulus
# expect: bodies[upper_arm].flexible.material.youngs_modulus
# command: modes
variant_of: ../../../models/pantographs/generic-highspeed-multibody-flexible-partial.yaml
bodies:
- name: upper_arm
  flexible:
    material:
      youngs_modulus:
        value: -70 GPa
        provenance: assumed
        source: x
