# problem: a body of negative inertia
# expect: bodies[lower_arm].inertia
# command: frf
variant_of: ../../../models/pantographs/generic-highspeed-multibody.yaml
bodies:
- name: lower_arm
  inertia:
    value: -3.8 kg*m**2
    provenance: assumed
    source: x
