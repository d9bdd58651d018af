# yaml-language-server: $schema=../pantocat/schemas/optimisation.schema.json
# The quick twin of head-suspension-optimise.yaml: same problem, a budget of 12 runs (one
# population) that takes under 10 minutes on two workers here.
name: Pneumatic head suspension optimisation, 300 km/h (quick)
simulation: head-suspension-pneumatic-300kmh.yaml
variables:
  - {path: pantograph.head_suspension.stiffness, bounds: [100 N/m, 3500 N/m]}
  - {path: pantograph.head_suspension.working_zone, bounds: [0 mm, 40 mm]}
  - {path: pantograph.head_suspension.orifice, bounds: [2e-9 m**3/(s*Pa), 1e-7 m**3/(s*Pa)]}
  - {path: pantograph.masses.head.mass, bounds: [5 kg, 9 kg]}
objective: std_N
constraints:
  mean_force: {target: 169 N, tolerance: 1 %}
  contact_loss: true
  piston_range: 30 mm
  hard_stop: true
penalty: 100 N
budget: 12
population: 6
seed: 1
