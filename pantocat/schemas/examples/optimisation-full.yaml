# yaml-language-server: $schema=../optimisation.schema.json
# An optimisation with every key: a weighted objective and every constraint.
name: Example optimisation
description: every key of an optimisation file
simulation: head-suspension-pneumatic-300kmh
variables:
  - {path: pantograph.head_suspension.stiffness, bounds: [100 N/m, 3500 N/m]}
  - {path: pantograph.masses.head.mass, bounds: [5 kg, 9 kg]}
objective: {weighted: {std_N: 1, max_N: 0.2}}
constraints:
  mean_force: {target: 169 N, tolerance: 1 %}
  contact_loss: true
  piston_range: 30 mm
  hard_stop: true
penalty: 100 N
budget: 24
population: 6
seed: 1
