# yaml-language-server: $schema=../pantocat/schemas/sweep.schema.json
# Mechanical spring boxes against pneumatic head suspensions (springs x0.1, no clearance) on the
# multibody pantograph, 55 m line, 300 km/h, mean force 157 N (docs/head-suspension.md).
name: Head suspension on the multibody pantograph, mechanical vs pneumatic, 300 km/h
simulation: head-suspension-multibody-300kmh.yaml
cases:
  - name: mb-mechanical
    parameters: {pantograph: ../models/pantographs/generic-highspeed-multibody.yaml}
  - name: mb-pneumatic-springs-x0.1
    parameters: {pantograph: ../models/pantographs/generic-highspeed-multibody-pneumatic.yaml}
