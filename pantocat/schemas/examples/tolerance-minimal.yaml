# yaml-language-server: $schema=../tolerance.schema.json
# The least a tolerance Monte Carlo needs: a simulation, how many cases, and one tolerance (sigma).
simulation: en50318-300kmh-fast
cases: 10
tolerances:
  dropper_length: {value: 10 mm, provenance: assumed, source: "example installation tolerance"}
