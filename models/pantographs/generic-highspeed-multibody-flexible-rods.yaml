# yaml-language-server: $schema=../../pantocat/schemas/pantograph.schema.json
# Generic high-speed single-arm pantograph, multibody, with the two rods flexible (issue 12).
# The same linkage as generic-highspeed-multibody.yaml (its header explains the geometry); the
# lower (tie) rod and the upper (levelling) rod are Craig-Bampton bodies meshed from their tube
# geometry, so their mass and inertia follow from the tubes (2.70 kg and 0.94 kg here against
# 2.5 kg and 1.5 kg of the rigid file, whose figures include the rod eyes). Not a real product:
# every value is representative and labelled `assumed`.
# Flexible bodies need the 3D pantograph (dimensions: 3): a planar run of this file is refused.
# `pantocat modes` computes the rods' reduced models.
# A variant of the rigid file (docs/multibody-pantograph.md, "Variants"): only the rods differ.
variant_of: generic-highspeed-multibody.yaml
name: Generic high-speed single-arm pantograph, flexible rods (multibody)
bodies:
  - name: lower_rod
    kind: flexible
    mass: null             # mass, centre of mass and inertia follow from the tube
    inertia: null
    centre_of_mass: null
    flexible:
      shape: tube
      axis: [B, C]                # from its base eye to its upper-arm eye; length: their distance
      outer_diameter: 30 mm
      wall: 2 mm
      material:
        name: structural steel
        youngs_modulus: {value: 210 GPa, provenance: assumed, source: "structural steel, handbook value"}
        poissons_ratio: {value: 0.3, provenance: assumed, source: "structural steel, handbook value"}
        density: {value: 7850 kg/m**3, provenance: assumed, source: "structural steel, handbook value"}
      mesh_size: 20 mm
      modes: 8
      interfaces: [B, C]
  - name: upper_rod
    kind: flexible
    mass: null
    inertia: null
    centre_of_mass: null
    flexible:
      shape: tube
      axis: [D, E]
      outer_diameter: 25 mm
      wall: 2.5 mm
      material:
        name: aluminium alloy 6082
        youngs_modulus: {value: 70 GPa, provenance: assumed, source: "wrought aluminium alloy, handbook value"}
        poissons_ratio: {value: 0.33, provenance: assumed, source: "wrought aluminium alloy, handbook value"}
        density: {value: 2700 kg/m**3, provenance: assumed, source: "wrought aluminium alloy, handbook value"}
      mesh_size: 20 mm
      modes: 8
      interfaces: [D, E]
