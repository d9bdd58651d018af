# problem: bounds without unit
# expect: variables[0].bounds
# command: optimise
name: bad
simulation: ../../../studies/head-suspension-pneumatic-300kmh.yaml
variables:
- path: pantograph.head_suspension.stiffness
  bounds:
  - 100
  - 3500
objective: std_N
budget: 4
population: 2
