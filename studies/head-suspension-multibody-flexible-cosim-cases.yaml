# yaml-language-server: $schema=../pantocat/schemas/sweep.schema.json
# Mechanical spring boxes against pneumatic head suspensions (springs x0.1, no clearance) on the
# fully flexible multibody pantograph, long high-speed line in 3D, co-simulation, 300 km/h, mean
# force 157 N (docs/head-suspension.md, beside the lumped, rigid multibody and EN-line cases).
name: Head suspension on the fully flexible multibody pantograph, long line, co-simulation, 300 km/h
simulation: head-suspension-multibody-flexible-cosim-300kmh.yaml
cases:
  - name: flex-cosim-mechanical
    parameters: {pantograph: ../models/pantographs/generic-highspeed-multibody-flexible-full.yaml}
  - name: flex-cosim-pneumatic-springs-x0.1
    parameters: {pantograph: ../models/pantographs/generic-highspeed-multibody-flexible-full-pneumatic.yaml}
