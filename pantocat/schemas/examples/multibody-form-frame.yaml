# yaml-language-server: $schema=../pantograph.schema.json
# A flexible frame whose members have sections of their own (3D only), given by the inner
# diameter of the tube instead of its wall, and the node sets of its interfaces by their radius.
variant_of: generic-highspeed-multibody-flexible-full
name: Example variant, frame members of their own section
bodies:
  - name: lower_arm
    flexible:
      outer_diameter: null
      wall: null
      interface_radius: 60 mm
      members:
        - {points: [A, K], outer_diameter: 80 mm, inner_diameter: 72.2 mm}
        - {points: [K, D], outer_diameter: 60 mm, wall: 4 mm}
