# yaml-language-server: $schema=../pantocat/schemas/switch.schema.json
# A crossed switch on the EN 50318 line at 250 km/h: the lumped 3D pantograph runs on the main line's
# contact wire and meets the turnout wire crossing it at x = 330 m (the hard spot, docs/railway-switch.md).
# The summary's crossing block: the force peak in the crossing zone, the same pass's peak without the
# turnout wire, the uplift of both wires at the crossing.
# pantocat switch studies/switch-crossing-250kmh.yaml --out runs/crossing --pictures
name: crossed switch on the EN 50318 line, 250 km/h, lumped 3D pantograph
study: switch
catenary: ../models/catenaries/switch/crossing-en50318.yaml
pantograph: ../models/pantographs/en50318-2mass.yaml
speed: 250 km/h         # the EN 50318 reference case's lower speed; crossed switches are passed at line speed on the main track
start: 290 m            # on the main line: 30 m before the turnout wire reaches the horn tip
end: 350 m              # 9 m past the zone where the turnout wire lies between the horn tips
strip_contact:          # the strip's law on both wires
  end_radius: {value: 20 mm, provenance: assumed, source: "rounded strip end, half the depth of a 40 mm strip on its carrier"}
  stiffness: {value: 50 kN/m, provenance: assumed, source: "penalty stiffness commonly used (EN 50318 secondary)"}
  damping: {value: 50 N*s/m, provenance: assumed, source: "numerical damping of the penalty"}
  friction: {value: 0.3, provenance: assumed, source: "copper on carbon, dry"}
time_step: 1 ms         # the EN 50318 3D study's step
