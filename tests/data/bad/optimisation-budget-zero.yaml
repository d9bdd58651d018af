# problem: no simulation allowed
# expect: budget
# command: optimise
name: bad
simulation: ../../../studies/head-suspension-pneumatic-300kmh.yaml
variables:
- path: pantograph.head_suspension.stiffness
  bounds:
  - 100 N/m
  - 3500 N/m
objective: std_N
budget: 0
population: 2
