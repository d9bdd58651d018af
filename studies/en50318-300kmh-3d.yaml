# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# EN 50318:2002 reference case at 300 km/h in 3D: the same files as en50318-300kmh.yaml, with the
# catenary's stagger (+-0.2 m zig-zag), the strip's working length and horns of the pantograph file.
name: EN 50318 reference, 300 km/h, 3D
dimensions: 3
catenary: ../models/catenaries/en50318-2002.yaml
pantographs:
  - {name: pantograph, model: ../models/pantographs/en50318-2mass.yaml, start: 10 m}
speed: 300 km/h
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used (EN 50318 secondary)"}
solver:
  time_step: 1 ms
  integrator: generalized_alpha
  spectral_radius: 0.5
analysis:
  filter: 20 Hz       # section: the two central spans (default)
