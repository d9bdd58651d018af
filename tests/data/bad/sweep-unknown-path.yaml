# problem: a parameter path that does not exist
# expect: grid.pantograph.masses.bow.mass
# command: sweep
name: bad
simulation: ../../../studies/en50318-300kmh-fast.yaml
grid:
- path: pantograph.masses.bow.mass
  values:
  - 6 kg
