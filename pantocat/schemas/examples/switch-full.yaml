# yaml-language-server: $schema=../switch.schema.json
# A switch study with every key: where the bow starts and ends its pass, every key of the strips'
# contact law, and the time step.
name: Example switch study
study: switch
catenary: switch-line-full.yaml
pantograph: lumped-full.yaml
speed: 40 km/h
start: 6 m
end: 24 m
strip_contact:
  end_radius: {value: 20 mm, provenance: assumed, source: "example"}
  stiffness: {value: 50 kN/m, provenance: assumed, source: "example"}
  exponent: 1.5
  damping: {value: 50 N*s/m, provenance: assumed, source: "example"}
  friction: {value: 0.3, provenance: assumed, source: "example"}
  slip_velocity: 2 mm/s
time_step: 0.25 ms
