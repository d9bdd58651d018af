# problem: 100 000 simulations of over a minute each: months on one worker (the study cost guard)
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
budget: 100000
population: 10
