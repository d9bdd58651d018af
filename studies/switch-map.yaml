# yaml-language-server: $schema=../pantocat/schemas/switch-map.schema.json
# The switch map: where does a turnout wire land on the multibody pantograph's bow, guided or straddled,
# over horizontal and vertical incidence and landing height, rigid and partially flexible bodies.
# pantocat switch-map studies/switch-map.yaml --out runs/switch-map --workers 2
name: switch map, multibody pantograph, 30 km/h
study: switch-map
switch: switch-30kmh-multibody.yaml
pantographs:
  rigid: ../models/pantographs/generic-highspeed-multibody.yaml
  flexible: ../models/pantographs/generic-highspeed-multibody-flexible-partial.yaml
grid:
  horizontal_incidence: [4 deg, 5 deg, 6 deg, 7 deg, 8 deg, 9 deg, 10 deg, 12 deg]
  vertical_incidence: [2 deg, 3 deg]
  landing_height: [0.1 m, 0.2 m]
