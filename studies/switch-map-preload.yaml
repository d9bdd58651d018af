# yaml-language-server: $schema=../pantocat/schemas/switch-map.schema.json
# The switch map of the rigid multibody pantograph again with the head-suspension preload varied: each
# strip's spring box set to 10 N and 70 N at mid stroke instead of its static share (40 N), so the bow,
# and with it the horns, sits (share - preload) / k = +8.6 / -8.6 mm off its design height under the strips.
# pantocat switch-map studies/switch-map-preload.yaml --out runs/switch-map-preload --workers 2
name: switch map, rigid multibody pantograph, head-suspension preload varied
study: switch-map
switch: switch-30kmh-multibody.yaml
pantographs:
  rigid: ../models/pantographs/generic-highspeed-multibody.yaml
preloads: [10 N, 70 N]
grid:
  horizontal_incidence: [4 deg, 5 deg, 6 deg, 7 deg, 8 deg]
  vertical_incidence: [2 deg, 3 deg]
  landing_height: [0.1 m]
