# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# The generic high-speed multibody pantograph with every linkage body flexible (Craig-Bampton lower
# and upper arm and bow as tube frames, both rods as tubes:
# models/pantographs/generic-highspeed-multibody-flexible-full.yaml) on the EN 50318 reference line
# at 300 km/h in 3D; otherwise en50318-300kmh-multibody-flexible-3d.yaml (the flexible rods), beside
# which docs/multibody-pantograph.md puts it. The reduced models are built once and cached.
name: EN 50318 line, fully flexible multibody pantograph, 300 km/h, 3D
dimensions: 3
catenary: ../models/catenaries/en50318-2002.yaml
pantographs:
  - {name: multibody, model: ../models/pantographs/generic-highspeed-multibody-flexible-full.yaml, start: 10 m}
speed: 300 km/h
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used (EN 50318 secondary)"}
solver:
  time_step: 1 ms
  spectral_radius: 0.5
analysis:
  filter: 20 Hz
