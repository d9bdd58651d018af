# yaml-language-server: $schema=../../pantocat/schemas/tolerance.schema.json
# Tolerance Monte Carlo of the EN 50318 line at 300 km/h on the fast solver (docs/defects.md):
# every dropper's length and every steady arm's height drawn from a normal distribution.
#   pantocat tolerance studies/tolerance/en50318-300kmh-tolerance.yaml [--cases N] [--workers 2]
# (in a folder of its own: the study files in studies/ are single runs, sweeps, validations and
# optimisations, which the study-file test and the regression record run one by one)
name: EN 50318 installation tolerances, 300 km/h, fast solver
simulation: ../en50318-300kmh-fast.yaml
cases: 200
seed: 1
tolerances:
  dropper_length: {value: 10 mm, provenance: assumed, source: "an example installation tolerance (sigma), not a standard's value"}
  steady_arm_height: {value: 15 mm, provenance: assumed, source: "an example installation tolerance (sigma), not a standard's value"}
limits:
  std_N: 36 N          # example acceptance limits: sigma and the extremes of the filtered force
  max_N: 250 N
  min_N: 20 N
