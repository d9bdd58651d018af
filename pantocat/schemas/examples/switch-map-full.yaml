# yaml-language-server: $schema=../switch-map.schema.json
# A switch map with every key: two pantographs, two head-suspension preloads and all three axes.
name: Example switch map
description: every key of a switch map
study: switch-map
switch: ../../../studies/switch-30kmh-multibody.yaml
pantographs:
  rigid: ../../../models/pantographs/generic-highspeed-multibody.yaml
  bushings: ../../../models/pantographs/generic-highspeed-multibody-bushings.yaml
preloads: [30 N, 50 N]
grid:
  horizontal_incidence: [6 deg, 9 deg]
  vertical_incidence: [2 deg, 3 deg]
  landing_height: [0.1 m, 0.2 m]
  element_length: [0.0625 m]
  time_step: [0.25 ms]
