# yaml-language-server: $schema=../validation.schema.json
# A validation: simulations and the ranges their statistics must fall in, with their provenance.
name: Example validation
provenance: assumed
cases:
  - simulation: en50318-250kmh
    ranges: {mean_N: [110, 120]}
