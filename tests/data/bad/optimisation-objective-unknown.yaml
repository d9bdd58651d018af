# problem: an objective that does not exist
# expect: objective
# command: optimise
name: bad
simulation: ../../../studies/head-suspension-pneumatic-300kmh.yaml
variables:
- path: pantograph.head_suspension.stiffness
  bounds:
  - 100 N/m
  - 3500 N/m
objective: beauty
budget: 4
population: 2
