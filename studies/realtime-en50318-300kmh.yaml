# yaml-language-server: $schema=../pantocat/schemas/simulation.schema.json
# The EN 50318 reference case at 300 km/h as a real-time catenary for a pantograph test rig
# (pantocat realtime, docs/realtime.md); `pantocat run` of this file is the offline run of the
# same model (the fast solver, the lumped pantograph in its own chain), `realtime:` then unused.
name: EN 50318 reference, 300 km/h, real-time catenary
catenary: ../models/catenaries/en50318-2002.yaml
pantographs:
  - {name: pantograph, model: ../models/pantographs/en50318-2mass.yaml, start: 10 m}
speed: 300 km/h
contact:
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used (EN 50318 secondary)"}
solver:
  mode: fast
  time_step: 1 ms     # the loop's period sets it (realtime.rate)
  integrator: generalized_alpha
  spectral_radius: 0.5
analysis:
  filter: 20 Hz
realtime:
  rate: 1 kHz           # one catenary step per period
  drive: force          # the rig sends the measured contact force per strip
  wait: 0.5 ms          # how long into a period the loop waits for the rig's message
  bridge_steps: 5       # missing messages bridged by extrapolation, then a safe stop
  compensation: 0 ms    # the rig's known delay, predicted over (0: off)
  connect_timeout: 5 s
