# yaml-language-server: $schema=../simulation.schema.json
# A simulation file with every key: a 3D run of two pantographs, one swaying laterally, the second
# holding a mean contact force, over a given distance and analysis section.
name: Example 3D run, two pantographs
description: every key of a simulation file
dimensions: 3
catenary: en50318-2002
pantographs:
  - name: leading
    model: en50318-2mass
    start: 210 m
    lateral: {offset: 0.05 m, sway: {amplitude: 0.1 m, frequency: 0.5 Hz}}
  - name: trailing
    model: en50318-2mass
    start: 10 m
    mean_force: 120 N
speed: 300 km/h
distance: 300 m
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used"}
  exponent: 1.0
  damping: {value: 0 N*s/m, provenance: assumed, source: "example"}
  friction: 0.0
solver:
  mode: monolithic
  time_step: 1 ms
  integrator: generalized_alpha
  spectral_radius: 0.5
  element_length: 0.5 m
  newton_tolerance: 1e-5
  modified_newton: true
  wire_model: ancf
  threads: 1
  graded_mesh: true
  coarse_element_length: 2 m
  fine_margin: 60 m
  mb_max_step: 0.25 ms
  mb_tolerance: 1e-6
  interpolation: hermite
analysis:
  section: [240 m, 360 m]
  filter: 20 Hz
outputs:
  solution_file: false
  write_period: 10 ms
  files: statistics
