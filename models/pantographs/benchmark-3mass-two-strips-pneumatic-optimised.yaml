# yaml-language-server: $schema=../../pantocat/schemas/pantograph.schema.json
# Best design of `pantocat optimise head-suspension-optimise-quick` (12 runs, seed 1; docs/head-suspension.md):
# benchmark-3mass-two-strips-pneumatic-soft.yaml with the four design variables replaced. Written by the
# optimiser (comments of the source file are not carried over).
name: Benchmark 3-mass, two strips, pneumatic head suspension, springs x0.1 (optimised)
type: lumped
masses:
- name: head
  mass:
    value: 5.01284 kg
    provenance: assumed
    source: optimised by head-suspension-optimise-quick.yaml (Pneumatic head suspension
      optimisation, 300 km/h (quick))
- name: frame
  mass:
    value: 9.0 kg
    provenance: secondary
    source: 55 m benchmark set (secondary)
  stiffness:
    value: 15500 N/m
    provenance: secondary
    source: 55 m benchmark set (secondary)
  damping:
    value: 0 N*s/m
    provenance: assumed
    source: not given by the set
- name: base
  mass:
    value: 7.5 kg
    provenance: secondary
    source: 55 m benchmark set (secondary)
  stiffness:
    value: 160 N/m
    provenance: secondary
    source: 55 m benchmark set; order of the k list interpreted, see benchmark-3mass.yaml
  damping:
    value: 100 N*s/m
    provenance: assumed
    source: not given by the set; typical frame damping
head_suspension:
  type: pneumatic
  piston_area:
    value: 10 cm**2
    provenance: assumed
    source: effective area of the order quoted for head air springs (10 cm2, reference
      notes)
  rod_area:
    value: 3 cm**2
    provenance: assumed
    source: rod of 19.5 mm diameter
  dead_volume_cap:
    value: 400 cm**3
    provenance: assumed
    source: chamber plus line volume; sets the sealed air-spring stiffness n p A^2
      / V
  dead_volume_rod:
    value: 400 cm**3
    provenance: assumed
    source: as the cap side
  polytropic_index:
    value: 1.3
    provenance: assumed
    source: between isothermal (1.0) and adiabatic (1.4), reference notes
  supply_pressure:
    value: 136.17 kPa
    provenance: assumed
    source: p_s A_rod = 40.85 N, each strip's share of the 81.70 N static uplift
  orifice:
    value: 4.30752e-08 m**3/(s*Pa)
    provenance: assumed
    source: optimised by head-suspension-optimise-quick.yaml (Pneumatic head suspension
      optimisation, 300 km/h (quick))
  valve_closing_pressure:
    value: 5 kPa
    provenance: assumed
    source: excess-flow valve closing pressure drop
  valve_leakage:
    value: 0.05
    provenance: assumed
    source: conductance left with the valve closed
  stiffness:
    value: 241.46 N/m
    provenance: assumed
    source: optimised by head-suspension-optimise-quick.yaml (Pneumatic head suspension
      optimisation, 300 km/h (quick))
  working_zone:
    value: 0.0314639 m
    provenance: assumed
    source: optimised by head-suspension-optimise-quick.yaml (Pneumatic head suspension
      optimisation, 300 km/h (quick))
  stroke:
    value: 40 mm
    provenance: assumed
    source: as the spring box's travel
  stop_stiffness:
    value: 1.0e5 N/m
    provenance: assumed
    source: rubber stop
  friction_force:
    value: 2 N
    provenance: assumed
    source: piston and rod seals
  friction_velocity:
    value: 1 mm/s
    provenance: assumed
    source: regularisation of the Coulomb friction
  damping:
    value: 10 N*s/m
    provenance: assumed
    source: viscous shear in the piston clearance
static_uplift:
  value: 81.70 N
  provenance: assumed
  source: 169 N mean force at 300 km/h (head-suspension studies) minus the aerodynamic
    87.30 N
aerodynamic:
  v2_coefficient:
    value: 0.0125712 N*s**2/m**2
    provenance: secondary
    source: 'EN 50367 AC target: 0.00097 N/(km/h)^2 = 0.0125712 N/(m/s)^2'
strips:
- name: front
  x_offset: 0.25 m
- name: rear
  x_offset: -0.25 m
