# yaml-language-server: $schema=../optimisation.schema.json
# The least an optimisation needs: the simulation, the design variables by path, a budget of runs.
simulation: head-suspension-pneumatic-300kmh
variables:
  - {path: pantograph.head_suspension.stiffness, bounds: [100 N/m, 3500 N/m]}
budget: 10
