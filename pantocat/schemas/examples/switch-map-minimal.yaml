# yaml-language-server: $schema=../switch-map.schema.json
# The least a switch map needs: the switch study it repeats and one axis of the grid.
study: switch-map
switch: switch-minimal.yaml
grid:
  horizontal_incidence: [6 deg, 9 deg]
