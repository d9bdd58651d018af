# yaml-language-server: $schema=../pantocat/schemas/sweep.schema.json
# A speed sweep on the EN 50318 reference line with the fast solver: how the contact force and the
# uplift grow with speed. `pantocat sweep sweep-speed-fast` (about 25 s on two cores).
name: EN 50318 reference line, 2-mass pantograph, speed sweep (fast solver)
simulation: en50318-300kmh-fast.yaml
sweep:
  speed: [200 km/h, 250 km/h, 300 km/h, 330 km/h]
