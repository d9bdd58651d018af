# yaml-language-server: $schema=../pantocat/schemas/optimisation.schema.json
# Optimisation of the pneumatic head suspension (issue #13): spring stiffness, working zone
# L_pneum, orifice and bow mass within realistic bounds, starting from case 3 (springs x0.1)
# on the 55 m line at 300 km/h. Objective: sigma of the contact force; constraints: mean force
# at 169 N, no contact loss, piston within +/-30 mm, no hard-stop contact.
# `pantocat optimise head-suspension-optimise` (about 60 runs: ~20 min on two workers).
name: Pneumatic head suspension optimisation, 300 km/h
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
budget: 60
population: 12
seed: 1
