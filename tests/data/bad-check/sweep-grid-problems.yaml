# a grid axis without values and an unknown key in it
simulation: en50318-300kmh-fast
grid:
  - {path: speed, values: [], step: 10 km/h}
