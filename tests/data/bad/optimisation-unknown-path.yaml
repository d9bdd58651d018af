# problem: a variable path that does not exist
# expect: variables[0].path
# command: optimise
name: bad
simulation: ../../../studies/head-suspension-pneumatic-300kmh.yaml
variables:
- path: pantograph.head_suspension.stifness
  bounds:
  - 1 N/m
  - 2 N/m
objective: std_N
budget: 4
population: 2
