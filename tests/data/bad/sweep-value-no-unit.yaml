# problem: a mass without unit
# expect: grid[0].values
# command: sweep
name: bad
simulation: ../../../studies/en50318-300kmh-fast.yaml
grid:
- path: pantograph.masses.head.mass
  values:
  - 6
