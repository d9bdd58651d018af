# yaml-language-server: $schema=../../pantocat/schemas/pantograph.schema.json
# Generic high-speed single-arm pantograph, multibody, with every linkage body (lower arm, upper arm, both rods, bow) flexible (issue 12).
# The partially flexible file (generic-highspeed-multibody-flexible-partial.yaml: its header explains
# the tubes, the planar-frame approximation and the masses) with the lower arm flexible too: lower
# arm 14.09 kg against the rigid file's 14. Not a real product: every value is representative and
# labelled `assumed`. Flexible bodies need the 3D pantograph (dimensions: 3): a planar run of this
# file is refused.
# A variant of the partial file, itself a variant of generic-highspeed-multibody.yaml
# (docs/multibody-pantograph.md, "Variants"): only the lower arm differs.
variant_of: generic-highspeed-multibody-flexible-partial.yaml
name: Generic high-speed single-arm pantograph, fully flexible (multibody)
bodies:
  - name: lower_arm
    kind: flexible
    mass: null             # mass, centre of mass and inertia follow from the tubes
    inertia: null
    centre_of_mass: null
    width: null
    flexible:
      shape: frame                # the arm A-K and its short lever K-D to the levelling rod
      # planar frame: the real arm's two tubes 0.6 m apart are one tube of about the same mass in the plane
      outer_diameter: 80 mm
      wall: 3.9 mm
      members:
        - {points: [A, K]}
        - {points: [K, D]}
      material:
        name: structural steel
        youngs_modulus: {value: 210 GPa, provenance: assumed, source: "structural steel, handbook value"}
        poissons_ratio: {value: 0.3, provenance: assumed, source: "structural steel, handbook value"}
        density: {value: 7850 kg/m**3, provenance: assumed, source: "structural steel, handbook value"}
      mesh_size: 25 mm
      modes: 8
      damping_ratio: {value: 0.02, provenance: assumed, source: "structural damping of bolted and welded steel or aluminium frames, typically 1-5 %; modal, each elastic mode"}
      interfaces: [A, K, D]
