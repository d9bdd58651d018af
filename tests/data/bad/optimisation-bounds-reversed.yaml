# problem: bounds with low above high
# expect: variables[0].bounds
# command: optimise
name: bad
simulation: ../../../studies/head-suspension-pneumatic-300kmh.yaml
variables:
- path: pantograph.head_suspension.stiffness
  bounds:
  - 3500 N/m
  - 100 N/m
objective: std_N
budget: 4
population: 2
