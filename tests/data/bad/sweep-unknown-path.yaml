# problem: a parameter path that does not exist
# expect: grid[0].path
# command: sweep
name: bad
simulation: ../../../studies/en50318-300kmh-fast.yaml
grid:
- path: pantograph.masses.bow.mass
  values:
  - 6 kg
