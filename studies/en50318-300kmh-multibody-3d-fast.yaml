# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# The generic high-speed multibody pantograph on the EN 50318 reference line at 300 km/h in 3D, on
# the fast catenary: the same files as en50318-300kmh-multibody-3d.yaml (stagger +-0.2 m, the
# strips' working length and horns of the pantograph file, the linkage of 3D rigid bodies), the
# line linearised about its 3D static state (solver/fast/model3d.py), the pantograph in Exudyn,
# coupled each 1 ms step (solver/fast_cosim.py). Differs from en50318-300kmh-multibody-3d.yaml only
# in solver.mode; compared with it in docs/multibody-pantograph.md.
name: EN 50318 line, multibody pantograph, 300 km/h, 3D, on the fast catenary
dimensions: 3
catenary: ../models/catenaries/en50318-2002.yaml
pantographs:
  - {name: multibody, model: ../models/pantographs/generic-highspeed-multibody.yaml, start: 10 m}
speed: 300 km/h
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used (EN 50318 secondary)"}
solver:
  mode: fast_cosim
  time_step: 1 ms
  spectral_radius: 0.5
analysis:
  filter: 20 Hz
