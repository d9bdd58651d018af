# yaml-language-server: $schema=../pantograph.schema.json
# The least a lumped pantograph file needs: one mass on a spring to the roof and its static uplift.
type: lumped
masses:
  - name: head
    mass: {value: 10 kg, provenance: assumed, source: "example"}
    stiffness: {value: 100 N/m, provenance: assumed, source: "example"}
    damping: {value: 50 N*s/m, provenance: assumed, source: "example"}
static_uplift: {value: 120 N, provenance: assumed, source: "example"}
