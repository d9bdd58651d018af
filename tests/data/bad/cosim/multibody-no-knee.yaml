# The generic multibody pantograph with its knee joint called 'elbow': no FRF point 'knee'
# (simulation-cosim-validation-no-knee.yaml).
variant_of: ../../../../models/pantographs/generic-highspeed-multibody.yaml
name: generic multibody, knee called elbow
joints:
  - {name: knee, remove: true}
  - {name: elbow, type: revolute, bodies: [lower_arm, upper_arm], point: K}
