# yaml-language-server: $schema=../pantograph.schema.json
# A lumped pantograph with every key: bump stops on a link, two strips with their working length
# and crown (3D), horns (3D, as tubes with their contact law), aerodynamic uplift. The head
# suspension's keys: see the shipped benchmark-3mass-two-strips-*.yaml files (head_suspension:
# mechanical or pneumatic).
name: Example three-mass pantograph
description: every key of a lumped pantograph file
type: lumped
masses:
  - name: head
    mass: {value: 6.0 kg, provenance: assumed, source: "example"}
    stiffness: {value: 7000 N/m, provenance: assumed, source: "example"}
    damping: {value: 0 N*s/m, provenance: assumed, source: "example"}
  - name: upper frame
    mass: {value: 9.0 kg, provenance: assumed, source: "example"}
    stiffness: {value: 14000 N/m, provenance: assumed, source: "example"}
    damping: {value: 0 N*s/m, provenance: assumed, source: "example"}
    stops: {up: 40 mm, down: 40 mm, stiffness: {value: 1e5 N/m, provenance: assumed, source: "example"}}
  - name: lower frame
    mass: {value: 17 kg, provenance: assumed, source: "example"}
    stiffness: {value: 80 N/m, provenance: assumed, source: "example"}
    damping: {value: 70 N*s/m, provenance: assumed, source: "example"}
static_uplift: {value: 120 N, provenance: assumed, source: "example"}
aerodynamic:
  v2_coefficient: {value: 0.00097 N*s**2/m**2, provenance: assumed, source: "example"}
  v1_coefficient: {value: 0 N*s/m, provenance: assumed, source: "example"}
strips:
  - name: front
    x_offset: -0.2 m
    length: {value: 1.1 m, provenance: assumed, source: "example"}
    crown: {value: 5 mm, provenance: assumed, source: "example"}
  - name: rear
    x_offset: 0.2 m
    length: {value: 1.1 m, provenance: assumed, source: "example"}
horns:
  bow_width: {value: 1.95 m, provenance: assumed, source: "example"}
  drop: {value: 0.2 m, provenance: assumed, source: "example"}
  # the horn as a tube with its own contact law (a switch study needs both)
  tube_radius: {value: 12 mm, provenance: assumed, source: "example"}
  contact:
    stiffness: {value: 5e5 N/m, provenance: assumed, source: "example"}
    exponent: 1
    damping: {value: 50 N*s/m, provenance: assumed, source: "example"}
    friction: {value: 0.3, provenance: assumed, source: "example"}
    slip_velocity: 1 mm/s
