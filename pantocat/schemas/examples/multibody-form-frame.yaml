# yaml-language-server: $schema=../pantograph.schema.json
# The other ways of giving a flexible body's section (3D only): a frame whose members have sections
# of their own, one by its inner diameter, and the node sets of its interfaces by their radius; a
# tube by its inner diameter instead of its wall.
variant_of: generic-highspeed-multibody-flexible-full
name: Example variant, sections given otherwise
bodies:
  - name: lower_arm
    flexible:
      outer_diameter: null
      wall: null
      interface_radius: 60 mm
      members:
        - {points: [A, K], outer_diameter: 80 mm, inner_diameter: 72.2 mm}
        - {points: [K, D], outer_diameter: 60 mm, wall: 4 mm}
  - name: lower_rod
    flexible:
      wall: null
      inner_diameter: 26.3 mm
