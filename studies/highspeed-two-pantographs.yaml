# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# Two identical 3-mass pantographs raised 200 m apart at 300 km/h on the long high-speed line
# (20 x 60 m), planar as the 55 m pair; the 400 m analysis section 300-700 m leaves five spans of entry before it
# and eight after it. highspeed-two-pantographs.yaml and highspeed-two-pantographs-cosim.yaml
# differ only in solver: mode (FE-only monolithic against the FE-MB co-simulation;
# docs/cosimulation.md compares them).
name: high-speed line, two pantographs 200 m apart, 300 km/h (monolithic)
catenary: ../models/catenaries/highspeed-25kv-60m.yaml
pantographs:
  - {name: leading, model: ../models/pantographs/benchmark-3mass.yaml, start: 230 m}
  - {name: trailing, model: ../models/pantographs/benchmark-3mass.yaml, start: 30 m}
speed: 300 km/h
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used"}
solver:
  mode: monolithic
  time_step: 1 ms
  spectral_radius: 0.5
analysis:
  section: [300 m, 700 m]
  filter: 20 Hz
