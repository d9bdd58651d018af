# yaml-language-server: $schema=../pantocat/schemas/validation.schema.json
# EN 50318:2002 validation: the reference case at two speeds against the acceptance ranges.
# Ranges: EN 50318:2002 Annex A as quoted by two independent secondary sources (a 2016 IEEE
# Trans. Power Delivery paper, Table III, and an open-source validator); the standard's text is
# not available to us.
name: EN 50318:2002 reference model
provenance: secondary
source: "EN 50318:2002 Annex A ranges, as quoted by two secondary sources"
cases:
  - simulation: en50318-250kmh.yaml
    ranges:
      mean_N: [110, 120]
      std_N: [26, 31]
      stat_max_N: [190, 210]
      stat_min_N: [20, 40]
      max_N: [175, 210]
      min_N: [50, 75]
      uplift_max_mm: [48, 55]
      contact_loss_pct: [0, 0]
  - simulation: en50318-300kmh.yaml
    ranges:
      mean_N: [110, 120]
      std_N: [32, 40]
      stat_max_N: [210, 230]
      stat_min_N: [-5, 20]
      max_N: [190, 225]
      min_N: [30, 55]
      uplift_max_mm: [55, 65]
      contact_loss_pct: [0, 0]
