# yaml-language-server: $schema=../sweep.schema.json
# A sweep of the speed: one case per value.
simulation: en50318-300kmh-fast
sweep:
  speed: [250 km/h, 300 km/h]
