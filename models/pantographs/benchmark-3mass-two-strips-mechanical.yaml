# yaml-language-server: $schema=../../pantocat/schemas/pantograph.schema.json
# The 55 m benchmark 3-mass pantograph with its head (bow) carried by two contact strips, each on
# its own mechanical head suspension (spring box) to the frame: the bow mass is shared equally by
# the strips, each spring box has half the benchmark's head stiffness, so the two strips moving
# together are the benchmark's 3-mass chain. The static uplift is set so that static +
# aerodynamic force is 169 N at 300 km/h (the head-suspension studies' mean force).
name: Benchmark 3-mass, two strips, mechanical head suspension
type: lumped
masses:          # head (bow) first; each hangs on a spring-damper to the mass below (the last: to the roof)
  - name: head
    mass: {value: 6.0 kg, provenance: secondary, source: "55 m benchmark set (secondary); shared by the two strips"}
  - name: frame
    mass: {value: 9.0 kg, provenance: secondary, source: "55 m benchmark set (secondary)"}
    stiffness: {value: 15500 N/m, provenance: secondary, source: "55 m benchmark set (secondary)"}
    damping: {value: 0 N*s/m, provenance: assumed, source: "not given by the set"}
  - name: base
    mass: {value: 7.5 kg, provenance: secondary, source: "55 m benchmark set (secondary)"}
    stiffness: {value: 160 N/m, provenance: secondary, source: "55 m benchmark set; order of the k list interpreted, see benchmark-3mass.yaml"}
    damping: {value: 100 N*s/m, provenance: assumed, source: "not given by the set; typical frame damping"}
head_suspension:   # per strip
  type: mechanical
  stiffness: {value: 3500 N/m, provenance: secondary, source: "half the 55 m benchmark set's 7000 N/m head spring: two strips in parallel"}
  damping: {value: 0 N*s/m, provenance: assumed, source: "not given by the set"}
  travel_up: {value: 40 mm, provenance: assumed, source: "typical spring-box travel of a high-speed head"}
  travel_down: {value: 40 mm, provenance: assumed, source: "typical spring-box travel of a high-speed head"}
  stop_stiffness: {value: 1.0e5 N/m, provenance: assumed, source: "rubber stop"}
static_uplift: {value: 81.70 N, provenance: assumed, source: "169 N mean force at 300 km/h (head-suspension studies) minus the aerodynamic 87.30 N"}
aerodynamic:
  v2_coefficient: {value: 0.0125712 N*s**2/m**2, provenance: secondary, source: "EN 50367 AC target: 0.00097 N/(km/h)^2 = 0.0125712 N/(m/s)^2"}
strips:
  - {name: front, x_offset: 0.25 m}
  - {name: rear, x_offset: -0.25 m}
