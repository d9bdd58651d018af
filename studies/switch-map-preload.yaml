# yaml-language-server: $schema=../pantocat/schemas/switch-map.schema.json
# The switch map of the rigid multibody pantograph again with the head-suspension preload varied: each
# strip's spring box set to 10, 40 (its static share) and 70 N at mid stroke, so the bow, and with it
# the horns, sits (share - preload) / k = +8.6, 0 and -8.6 mm off its design height under the strips;
# a fine horizontal step around the limit at 2 deg / 0.1 m (geometric limits 6.42, 6.28, 6.16 deg).
# pantocat switch-map studies/switch-map-preload.yaml --out runs/switch-map-preload --workers 2
name: switch map, rigid multibody pantograph, head-suspension preload varied
study: switch-map
switch: switch-30kmh-multibody.yaml
pantographs:
  rigid: ../models/pantographs/generic-highspeed-multibody.yaml
preloads: [10 N, 40 N, 70 N]
grid:
  horizontal_incidence: [5.75 deg, 6 deg, 6.25 deg, 6.5 deg, 6.75 deg]
  vertical_incidence: [2 deg]
  landing_height: [0.1 m]
