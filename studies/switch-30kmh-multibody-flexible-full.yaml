# yaml-language-server: $schema=../pantocat/schemas/switch.schema.json
# A turnout wire landing on the bow at a switch, 30 km/h, the 3D multibody pantograph (every linkage body flexible):
# two independent strips on their spring boxes, the horns on the bow (tubes moving with the bow).
# pantocat switch studies/switch-30kmh-multibody-flexible-full.yaml --out runs/switch-multibody-flexible-full
name: switch 7.5 deg / 2 deg, 30 km/h, multibody pantograph (every linkage body flexible)
study: switch
catenary: ../models/catenaries/switch/turnout-7.5deg.yaml
pantograph: ../models/pantographs/generic-highspeed-multibody-flexible-full.yaml
speed: 30 km/h
start: 4 m              # bow centre at t = 0: the turnout wire still beyond the horn tip (z = 1.0 m at x = 6.05 m)
end: 12 m               # past the landing on the strips (the wire then climbs away towards the crossing)
strip_contact:
  end_radius: {value: 20 mm, provenance: assumed, source: "rounded strip end, half the depth of a 40 mm strip on its carrier"}
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used (EN 50318 secondary)"}
  damping: {value: 50 N*s/m, provenance: assumed, source: "numerical damping of the penalty"}
  friction: {value: 0.3, provenance: assumed, source: "copper on carbon, dry"}
time_step: 0.25 ms      # at 0.5 ms the solve failed at the horn's first contact (t = 0.306 s, x = 6.55 m); the partially flexible one (rigid lower arm) runs at 0.5 ms
