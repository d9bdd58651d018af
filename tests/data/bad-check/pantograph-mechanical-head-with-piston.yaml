# a mechanical head suspension given a pneumatic key, and without its travels
type: lumped
head_suspension:
  type: mechanical
  stiffness: {value: 7000 N/m, provenance: assumed, source: "test"}
  stop_stiffness: {value: 1e5 N/m, provenance: assumed, source: "test"}
  piston_area: {value: 1e-3 m**2, provenance: assumed, source: "test"}
masses:
  - name: bow
    mass: {value: 6 kg, provenance: assumed, source: "test"}
  - name: frame
    mass: {value: 9 kg, provenance: assumed, source: "test"}
    stiffness: {value: 100 N/m, provenance: assumed, source: "test"}
    damping: {value: 50 N*s/m, provenance: assumed, source: "test"}
static_uplift: {value: 120 N, provenance: assumed, source: "test"}
strips:
  - {name: front, x_offset: -0.2 m}
  - {name: rear, x_offset: 0.2 m}
