# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# EN 50318:2002 reference case at 300 km/h in 3D with the fast solver: the same files as
# en50318-300kmh-3d.yaml (stagger +-0.2 m, the strip's working length and horns of the pantograph
# file), the line linearised about its 3D static state (docs/modelling.md, "3D on the fast solver").
# Differs from en50318-300kmh-3d.yaml only in solver.mode.
name: EN 50318 reference, 300 km/h, 3D, fast solver
dimensions: 3
catenary: ../models/catenaries/en50318-2002.yaml
pantographs:
  - {name: pantograph, model: ../models/pantographs/en50318-2mass.yaml, start: 10 m}
speed: 300 km/h
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used (EN 50318 secondary)"}
solver:
  mode: fast
  time_step: 1 ms
  integrator: generalized_alpha
  spectral_radius: 0.5
analysis:
  filter: 20 Hz       # section: the two central spans (default)
