# a range given as one number, an unknown quantity
name: broken validation
provenance: assumed
cases:
  - simulation: en50318-250kmh
    ranges: {mean_N: 115, sigma_N: [26, 31]}
