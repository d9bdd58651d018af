# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# The generic high-speed multibody pantograph with flexible rods (Craig-Bampton tie rod and levelling
# rod, models/pantographs/generic-highspeed-multibody-flexible-rods.yaml) on the fast catenary:
# en50318-300kmh-multibody-fast.yaml with the flexible file. The co-simulation builds the pantograph
# in a 3D Exudyn system of its own (reduced-order bodies sit on 3D nodes) and meets the planar line
# at the strips (solver/fast_cosim.py). Compared with the monolithic 3D run of the same pantograph
# (en50318-300kmh-multibody-flexible-3d.yaml, zero stagger) in docs/flexible-bodies.md.
name: EN 50318 line, multibody pantograph with flexible rods, 300 km/h, on the fast catenary
catenary: ../models/catenaries/en50318-2002.yaml
pantographs:
  - {name: multibody, model: ../models/pantographs/generic-highspeed-multibody-flexible-rods.yaml, start: 10 m}
speed: 300 km/h
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used (EN 50318 secondary)"}
solver:
  mode: fast_cosim
  time_step: 1 ms
  spectral_radius: 0.5
analysis:
  filter: 20 Hz
