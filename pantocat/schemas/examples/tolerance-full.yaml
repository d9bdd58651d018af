# yaml-language-server: $schema=../tolerance.schema.json
# A tolerance Monte Carlo with every key: each tolerance, the seed, and acceptance limits.
name: Example tolerance study
simulation: en50318-300kmh-3d-fast
cases: 20
seed: 7
tolerances:
  dropper_length: {value: 10 mm, provenance: assumed, source: "example installation tolerance"}
  steady_arm_height: {value: 15 mm, provenance: assumed, source: "example installation tolerance"}
  stagger: {value: 30 mm, provenance: assumed, source: "example installation tolerance"}
limits:
  mean_N: 200 N
  std_N: 36 N
  max_N: 250 N
  min_N: 20 N
  contact_loss_pct: 0
  uplift_max_mm: 60 mm
