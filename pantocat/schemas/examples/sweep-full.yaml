# yaml-language-server: $schema=../sweep.schema.json
# A grid sweep: every combination of the values of parameters given by path (the third form,
# named cases with their own parameters, is studies/head-suspension-cases.yaml).
name: Example grid sweep
description: speed and contact-wire tension
simulation: en50318-300kmh-fast
grid:
  - {path: speed, values: [250 km/h, 300 km/h]}
  - {path: catenary.contact_wire.tension, values: [20 kN, 22 kN]}
