# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# The generic high-speed multibody pantograph with flexible rods (Craig-Bampton tie rod and levelling
# rod, models/pantographs/generic-highspeed-multibody-flexible-rods.yaml) on the EN 50318 reference
# line at 300 km/h in 3D; otherwise en50318-300kmh-multibody-3d.yaml (the rigid linkage), beside
# which docs/multibody-pantograph.md puts it. The rods' reduced models are built once and cached.
name: EN 50318 line, multibody pantograph with flexible rods, 300 km/h, 3D
dimensions: 3
catenary: ../models/catenaries/en50318-2002.yaml
pantographs:
  - {name: multibody, model: ../models/pantographs/generic-highspeed-multibody-flexible-rods.yaml, start: 10 m}
speed: 300 km/h
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used (EN 50318 secondary)"}
solver:
  time_step: 1 ms
  spectral_radius: 0.5
analysis:
  filter: 20 Hz
