# yaml-language-server: $schema=../../pantocat/schemas/pantograph.schema.json
# The two-strip benchmark 3-mass pantograph (benchmark-3mass-two-strips-mechanical.yaml) with a
# passive pneumatic head suspension under each strip: a double-acting cylinder whose chambers
# are fed by one supply through an excess-flow valve, two unpreloaded springs outside the
# working zone L_pneum, a hard stop. The supply pressure is chosen so that p_s A_rod equals each
# strip's share of the static uplift: the piston then sits at the centre of its working zone.
# The springs here have the mechanical box's stiffness and no clearance (study case 2); the
# head-suspension study varies them by parameter path.
name: Benchmark 3-mass, two strips, pneumatic head suspension
type: lumped
masses:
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
  type: pneumatic
  piston_area: {value: 10 cm**2, provenance: assumed, source: "effective area of the order quoted for head air springs (10 cm2, reference notes)"}
  rod_area: {value: 3 cm**2, provenance: assumed, source: "rod of 19.5 mm diameter"}
  dead_volume_cap: {value: 400 cm**3, provenance: assumed, source: "chamber plus line volume; sets the sealed air-spring stiffness n p A^2 / V"}
  dead_volume_rod: {value: 400 cm**3, provenance: assumed, source: "as the cap side"}
  polytropic_index: {value: 1.3, provenance: assumed, source: "between isothermal (1.0) and adiabatic (1.4), reference notes"}
  supply_pressure: {value: 136.17 kPa, provenance: assumed, source: "p_s A_rod = 40.85 N, each strip's share of the 81.70 N static uplift"}
  orifice: {value: 1.3e-8 m**3/(s*Pa), provenance: assumed, source: "chamber time constant V / (n p_s G) of about 0.1 s"}
  valve_closing_pressure: {value: 5 kPa, provenance: assumed, source: "excess-flow valve closing pressure drop"}
  valve_leakage: {value: 0.05, provenance: assumed, source: "conductance left with the valve closed"}
  stiffness: {value: 3500 N/m, provenance: assumed, source: "nominal: the mechanical spring box's k0 (case 2 of the head-suspension study)"}
  working_zone: {value: 0 mm, provenance: assumed, source: "no clearance (case 2); the study varies it"}
  stroke: {value: 40 mm, provenance: assumed, source: "as the spring box's travel"}
  stop_stiffness: {value: 1.0e5 N/m, provenance: assumed, source: "rubber stop"}
  friction_force: {value: 2 N, provenance: assumed, source: "piston and rod seals"}
  friction_velocity: {value: 1 mm/s, provenance: assumed, source: "regularisation of the Coulomb friction"}
  damping: {value: 10 N*s/m, provenance: assumed, source: "viscous shear in the piston clearance"}
static_uplift: {value: 81.70 N, provenance: assumed, source: "169 N mean force at 300 km/h (head-suspension studies) minus the aerodynamic 87.30 N"}
aerodynamic:
  v2_coefficient: {value: 0.0125712 N*s**2/m**2, provenance: secondary, source: "EN 50367 AC target: 0.00097 N/(km/h)^2 = 0.0125712 N/(m/s)^2"}
strips:
  - {name: front, x_offset: 0.25 m}
  - {name: rear, x_offset: -0.25 m}
