# problem: a grid axis without values
# expect: grid[0].values
# command: sweep
name: bad
simulation: ../../../studies/en50318-300kmh-fast.yaml
grid:
- path: speed
  values: []
