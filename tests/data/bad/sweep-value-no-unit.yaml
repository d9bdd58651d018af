# problem: a mass without unit
# expect: grid.pantograph.masses.head.mass
# command: sweep
name: bad
simulation: ../../../studies/en50318-300kmh-fast.yaml
grid:
- path: pantograph.masses.head.mass
  values:
  - 6
