# a mass without its name, a strip given as text, an aerodynamic coefficient without provenance
type: lumped
masses:
  - mass: {value: 10 kg, provenance: assumed, source: "test"}
    stiffness: {value: 100 N/m, provenance: assumed, source: "test"}
    damping: {value: 50 N*s/m, provenance: assumed, source: "test"}
static_uplift: {value: 120 N, provenance: assumed, source: "test"}
aerodynamic:
  v2_coefficient: 0.001 N*s**2/m**2
strips:
  - front
