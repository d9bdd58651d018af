# yaml-language-server: $schema=../../pantocat/schemas/pantograph.schema.json
# Three-mass pantograph quoted with the 55 m benchmark catenary set.
# The source lists m = 6.0 / 9.0 / 7.5 kg (head / frame / base) and k = 160 / 15 500 / 7 000 N/m
# without saying which spring joins which masses. We read the stiffnesses from the roof up
# (roof-base 160, base-frame 15 500, frame-head 7 000): a 160 N/m head suspension would put the
# head mode at 0.8 Hz, which no pantograph has. Damping is not given by the set.
name: Benchmark 3-mass pantograph (55 m set)
type: lumped
masses:          # head first; each hangs on a spring-damper to the mass below (the last: to the roof)
  - name: head
    mass: {value: 6.0 kg, provenance: secondary, source: "55 m benchmark set (secondary)"}
    stiffness: {value: 7000 N/m, provenance: secondary, source: "55 m benchmark set; order of the k list interpreted, see header"}
    damping: {value: 0 N*s/m, provenance: assumed, source: "not given by the set"}
  - name: frame
    mass: {value: 9.0 kg, provenance: secondary, source: "55 m benchmark set (secondary)"}
    stiffness: {value: 15500 N/m, provenance: secondary, source: "55 m benchmark set (secondary)"}
    damping: {value: 0 N*s/m, provenance: assumed, source: "not given by the set"}
  - name: base
    mass: {value: 7.5 kg, provenance: secondary, source: "55 m benchmark set (secondary)"}
    stiffness: {value: 160 N/m, provenance: secondary, source: "55 m benchmark set; order of the k list interpreted, see header"}
    damping: {value: 100 N*s/m, provenance: assumed, source: "not given by the set; typical frame damping"}
static_uplift: {value: 70 N, provenance: secondary, source: "EN 50367 AC target Fm(v) = 0.00097 v^2 + 70 N: static part"}
aerodynamic:
  v2_coefficient: {value: 0.0125712 N*s**2/m**2, provenance: secondary, source: "EN 50367 AC target: 0.00097 N/(km/h)^2 = 0.0125712 N/(m/s)^2"}
strips:
  - {name: head, x_offset: 0 m}
