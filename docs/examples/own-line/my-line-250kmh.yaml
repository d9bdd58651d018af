# yaml-language-server: $schema=../../../pantocat/schemas/simulation.schema.json
# The example line of docs/own-line.md under the EN 50318 two-mass pantograph at 250 km/h, fast solver.
name: Example line, 250 km/h
catenary: my-line.yaml
pantographs:
  - {model: en50318-2mass, start: 10 m, mean_force: 130.6 N}   # the EN 50367 target at 250 km/h
speed: 250 km/h
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used (EN 50318 secondary)"}
solver:
  mode: fast
  time_step: 1 ms
