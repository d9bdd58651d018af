# yaml-language-server: $schema=../pantocat/schemas/sweep.schema.json
# Mechanical against passive pneumatic head suspensions (issue #13), cases 1-6, 300 km/h on the
# 55 m benchmark line, two-strip 3-mass pantograph, mean force 169 N.
# `pantocat sweep head-suspension-cases` (table and figures in docs/head-suspension.md).
name: Head suspension, mechanical vs pneumatic, 300 km/h
simulation: head-suspension-300kmh.yaml
cases:
  - name: 1-mechanical
    parameters: {pantograph: ../models/pantographs/benchmark-3mass-two-strips-mechanical.yaml}
  - name: 2-pneumatic-nominal-springs
    parameters: {pantograph: ../models/pantographs/benchmark-3mass-two-strips-pneumatic.yaml}
  - name: 3-pneumatic-springs-x0.1
    parameters: {pantograph: ../models/pantographs/benchmark-3mass-two-strips-pneumatic.yaml,
                 pantograph.head_suspension.stiffness: 350 N/m}
  - name: 4-as-3-clearance-2cm
    parameters: {pantograph: ../models/pantographs/benchmark-3mass-two-strips-pneumatic.yaml,
                 pantograph.head_suspension.stiffness: 350 N/m, pantograph.head_suspension.working_zone: 2 cm}
  - name: 5-as-3-bow-mass+25%
    parameters: {pantograph: ../models/pantographs/benchmark-3mass-two-strips-pneumatic.yaml,
                 pantograph.head_suspension.stiffness: 350 N/m, pantograph.masses.head.mass: 7.5 kg}
  - name: 6-as-3-bow-mass+50%
    parameters: {pantograph: ../models/pantographs/benchmark-3mass-two-strips-pneumatic.yaml,
                 pantograph.head_suspension.stiffness: 350 N/m, pantograph.masses.head.mass: 9.0 kg}
