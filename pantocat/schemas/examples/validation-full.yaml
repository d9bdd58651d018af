# yaml-language-server: $schema=../validation.schema.json
# A validation with every key: every quantity that can be given a range.
name: Example validation, every range
provenance: assumed
source: "example ranges"
cases:
  - simulation: en50318-250kmh
    ranges:
      mean_N: [110, 120]
      std_N: [26, 31]
      stat_max_N: [190, 210]
      stat_min_N: [20, 40]
      max_N: [175, 210]
      min_N: [50, 75]
      uplift_max_mm: [48, 55]
      contact_loss_pct: [0, 0]
