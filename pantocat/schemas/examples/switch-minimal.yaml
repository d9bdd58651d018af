# yaml-language-server: $schema=../switch.schema.json
# The least a switch study needs: the switch, a pantograph whose horns are tubes with their own
# contact law, the speed and the strips' contact law with the radius of their rounded ends.
study: switch
catenary: switch-line-minimal.yaml
pantograph: lumped-full.yaml
speed: 30 km/h
strip_contact:
  end_radius: {value: 20 mm, provenance: assumed, source: "example"}
  stiffness: {value: 50 kN/m, provenance: assumed, source: "example"}
