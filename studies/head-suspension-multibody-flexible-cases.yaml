# yaml-language-server: $schema=../pantocat/schemas/sweep.schema.json
# Mechanical spring boxes against pneumatic head suspensions (springs x0.1, no clearance) on the
# fully flexible multibody pantograph, EN 50318 line in 3D, 300 km/h, mean force 157 N
# (docs/head-suspension.md, beside the lumped and rigid multibody cases).
name: Head suspension on the fully flexible multibody pantograph, mechanical vs pneumatic, 300 km/h
simulation: head-suspension-multibody-flexible-300kmh.yaml
cases:
  - name: flex-mechanical
    parameters: {pantograph: ../models/pantographs/generic-highspeed-multibody-flexible-full.yaml}
  - name: flex-pneumatic-springs-x0.1
    parameters: {pantograph: ../models/pantographs/generic-highspeed-multibody-flexible-full-pneumatic.yaml}
