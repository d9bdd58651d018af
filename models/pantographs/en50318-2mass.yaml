# yaml-language-server: $schema=../../pantocat/schemas/pantograph.schema.json
# Two-mass pantograph of the EN 50318:2002 reference case (candidate values).
name: EN 50318 reference pantograph, 2 masses
type: lumped
masses:          # head first; each hangs on a spring-damper to the mass below (the last: to the roof)
  - name: head
    mass: {value: 7.2 kg, provenance: secondary, source: "EN 50318 reference pantograph (one secondary source)"}
    stiffness: {value: 4200 N/m, provenance: secondary, source: "k1, EN 50318 reference pantograph (secondary)"}
    damping: {value: 10 N*s/m, provenance: secondary, source: "c1, EN 50318 reference pantograph (secondary)"}
  - name: frame
    mass: {value: 15 kg, provenance: secondary, source: "EN 50318 reference pantograph (secondary)"}
    stiffness: {value: 50 N/m, provenance: secondary, source: "k2, EN 50318 reference pantograph (secondary)"}
    damping: {value: 90 N*s/m, provenance: secondary, source: "c2, EN 50318 reference pantograph (secondary)"}
static_uplift: {value: 120 N, provenance: assumed, source: "recalled value, not confirmed by a source we hold"}
aerodynamic:
  v2_coefficient: {value: 0 N*s**2/m**2, provenance: assumed, source: "the reference case has no aerodynamic force"}
strips:
  - name: head
    x_offset: 0 m
    # 3D only (dimensions: 3): the reference model is vertical; head geometry of a typical high-speed bow
    length: {value: 1.1 m, provenance: assumed, source: "working length of a typical high-speed strip (1.0-1.2 m)"}
horns:       # 3D only
  bow_width: {value: 1.95 m, provenance: secondary, source: "1 950 mm pantograph head (TSI Energy, Regulation (EU) 1301/2014, 4.2.9.2; secondary)"}
  drop: {value: 0.2 m, provenance: assumed, source: "fall of the horn from strip end to tip, typical bow drawing"}
  # the horn as a tube around its centreline: the contact of a turnout wire at a switch (3D only)
  tube_radius: {value: 12 mm, provenance: assumed, source: "horn tube of 24 mm diameter, typical bow drawing; a wire must not sink into it"}
  contact:
    stiffness: {value: 5e5 N/m, provenance: assumed, source: "10x the strip's 50 kN/m: 100 N sinks a wire 0.2 mm into the 12 mm tube"}
    damping: {value: 50 N*s/m, provenance: assumed, source: "numerical damping of the penalty, as the strip's"}
    friction: {value: 0.3, provenance: secondary, source: "copper wire on a steel/aluminium horn, dry: mu 0.2-0.4 (tribology handbooks, secondary)"}
