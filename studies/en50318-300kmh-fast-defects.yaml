# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# The EN 50318 reference case at 300 km/h on the fast solver, on the line with a hard spot (5 kg
# at 313.75 m) and a broken dropper (x = 270 m) in the analysis section (docs/defects.md).
# Differs from en50318-300kmh-fast.yaml only in the catenary.
name: EN 50318 reference with defects, 300 km/h, fast solver
catenary: ../models/catenaries/en50318-2002-defects.yaml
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
