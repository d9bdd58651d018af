# yaml-language-server: $schema=../../pantocat/schemas/pantograph.schema.json
# generic-highspeed-multibody-flexible-full.yaml (every linkage body a Craig-Bampton frame or tube)
# with the passive pneumatic head suspension of generic-highspeed-multibody-pneumatic.yaml under
# each strip (springs 0.1 x the spring box, no clearance), for the head-suspension study on the
# flexible pantograph (docs/head-suspension.md). A variant of the full flexible file: only the two
# strips' suspensions differ (the spring box's travels removed, its stop stiffness kept);
# `&pneumatic` / `*pneumatic`: the rear strip's suspension is the front one's.
variant_of: generic-highspeed-multibody-flexible-full.yaml
name: Generic high-speed multibody pantograph, fully flexible, pneumatic head suspension
head:
  strips:
    - name: front
      suspension: &pneumatic
        type: pneumatic
        travel_up: null
        travel_down: null
        piston_area: {value: 10 cm**2, provenance: assumed, source: "effective area of the order quoted for head air springs (10 cm2, reference notes)"}
        rod_area: {value: 3 cm**2, provenance: assumed, source: "rod of 19.5 mm diameter"}
        dead_volume_cap: {value: 400 cm**3, provenance: assumed, source: "chamber plus line volume"}
        dead_volume_rod: {value: 400 cm**3, provenance: assumed, source: "as the cap side"}
        polytropic_index: {value: 1.3, provenance: assumed, source: "between isothermal (1.0) and adiabatic (1.4)"}
        supply_pressure: {value: 321.1 kPa, provenance: assumed, source: "p_s A_rod = 96.3 N: half the 157.3 N contact force at 300 km/h plus the strip weight (as generic-highspeed-multibody-pneumatic.yaml)"}
        orifice: {value: 1.1e-8 m**3/(s*Pa), provenance: assumed, source: "chamber time constant V / (n p_s G) of about 0.1 s"}
        valve_closing_pressure: {value: 5 kPa, provenance: assumed, source: "excess-flow valve closing pressure drop"}
        valve_leakage: {value: 0.05, provenance: assumed, source: "conductance left with the valve closed"}
        stiffness: {value: 350 N/m, provenance: assumed, source: "0.1 x the spring box's 3500 N/m (head-suspension study)"}
        working_zone: {value: 0 mm, provenance: assumed, source: "no clearance"}
        stroke: {value: 0.03 m, provenance: assumed, source: "as the spring box's +/-30 mm"}
        friction_force: {value: 2 N, provenance: assumed, source: "piston and rod seals"}
        friction_velocity: {value: 1 mm/s, provenance: assumed, source: "regularisation of the Coulomb friction"}
        damping: {value: 10 N*s/m, provenance: assumed, source: "viscous shear in the piston clearance"}
    - name: rear
      suspension: *pneumatic
