# yaml-language-server: $schema=../../pantocat/schemas/pantograph.schema.json
# Generic high-speed single-arm pantograph, multibody, with the upper arm, both rods and the bow flexible (issue 12).
# The same linkage as generic-highspeed-multibody.yaml (its header explains the geometry). Flexible
# bodies are Craig-Bampton bodies meshed from tubes: the rods as `shape: tube`, the arms and the bow
# as `shape: frame` (tubes between drawing-pose points, one solid). Planar-frame approximation: the
# lower arm's two tubes 0.6 m apart and the upper arm's 0.4 m apart are one tube each in the drawing
# plane, and the bow's lateral extent (strip carriers, horns) is lumped into a planar frame, so these
# bodies are stiff in the plane as the real ones and too soft out of it (see docs/flexible-bodies.md).
# Tube sizes were chosen so that the masses follow the rigid file: lower arm 14.09 kg (14), upper arm
# 8.03 kg (8), tie rod 2.52 kg (2.5), levelling rod 1.51 kg (1.5), bow 6.00 kg (6); centres of mass
# and inertias follow from the tubes (bow: 0.12 kg m^2 about z against the rigid file's 1.4, which
# is m L^2/12 of its 1.7 m lateral length). The bow's point BC between the strip seats carries the
# aerodynamic force. Not a real product: every value is representative and labelled `assumed`.
# Flexible bodies need the 3D pantograph (dimensions: 3): a planar run of this file is refused.
# A variant of the rigid file (docs/multibody-pantograph.md, "Variants"): the point BC and the four
# flexible bodies differ; a flexible body's mass, centre of mass and inertia follow from its tubes,
# so the rigid file's are removed (`mass: null`, ...). `&steel` / `*steel`: one material, used twice.
variant_of: generic-highspeed-multibody.yaml
name: Generic high-speed single-arm pantograph, partially flexible (multibody)
points:
  BC: [-0.3523 m, 1.53 m]     # bow centre between the strip seats (flexible bow: where the aerodynamic force acts)
bodies:
  - name: upper_arm
    kind: flexible
    mass: null
    inertia: null
    centre_of_mass: null
    width: null
    flexible:
      shape: frame                # the arm K-H and its extension K-C behind the knee (tie-rod eye)
      # planar frame: the real arm's two tubes 0.4 m apart are one tube of about the same mass in the plane
      outer_diameter: 90 mm
      wall: 4.95 mm
      members:
        - {points: [K, H]}
        - {points: [K, C]}
      material: &aluminium
        name: aluminium alloy 6082
        youngs_modulus: {value: 70 GPa, provenance: assumed, source: "wrought aluminium alloy, handbook value"}
        poissons_ratio: {value: 0.33, provenance: assumed, source: "wrought aluminium alloy, handbook value"}
        density: {value: 2700 kg/m**3, provenance: assumed, source: "wrought aluminium alloy, handbook value"}
      mesh_size: 25 mm
      modes: 8
      damping_ratio: &structural_damping {value: 0.02, provenance: assumed, source: "structural damping of bolted and welded steel or aluminium frames, typically 1-5 %; modal, each elastic mode"}
      interfaces: [K, C, H]
  - name: lower_rod
    kind: flexible
    mass: null
    inertia: null
    centre_of_mass: null
    flexible:
      shape: tube
      axis: [B, C]                # from its base eye to its upper-arm eye; length: their distance
      outer_diameter: 30 mm
      wall: 1.85 mm               # 2.52 kg: the rigid file's 2.5 kg
      material: &steel
        name: structural steel
        youngs_modulus: {value: 210 GPa, provenance: assumed, source: "structural steel, handbook value"}
        poissons_ratio: {value: 0.3, provenance: assumed, source: "structural steel, handbook value"}
        density: {value: 7850 kg/m**3, provenance: assumed, source: "structural steel, handbook value"}
      mesh_size: 20 mm
      modes: 8
      damping_ratio: *structural_damping
      interfaces: [B, C]
  - name: upper_rod
    kind: flexible
    mass: null
    inertia: null
    centre_of_mass: null
    flexible:
      shape: tube
      axis: [D, E]
      outer_diameter: 30 mm
      wall: 3.4 mm                # 1.51 kg: the rigid file's 1.5 kg
      material: *aluminium
      mesh_size: 20 mm
      modes: 8
      damping_ratio: *structural_damping
      interfaces: [D, E]
  - name: bow
    kind: flexible
    mass: null
    inertia: null
    centre_of_mass: null
    flexible:
      shape: frame                # cross beam SR-SF carrying the strips, post to the pivot H, lever H-E
      # planar frame: the head's lateral extent (strip carriers, horns) is lumped into steel tubes in the plane
      outer_diameter: 60 mm
      wall: 6.5 mm
      members:
        - {points: [SR, BC]}
        - {points: [BC, SF]}
        - {points: [BC, H]}
        - {points: [H, E]}
      material: *steel
      mesh_size: 20 mm
      modes: 8
      damping_ratio: *structural_damping
      interfaces: [SR, H, E, BC, SF]   # strip seat, pivot, levelling rod, aerodynamic load (BC), strip seat: the chord SR-SF is level, like the rigid bow's frame (the strips slide along its y)
