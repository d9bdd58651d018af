# yaml-language-server: $schema=../../pantocat/schemas/pantograph.schema.json
# The 55 m benchmark 3-mass pantograph with the head geometry a 3D run needs: the strip's working
# length and the horns (the benchmark set is vertical and gives neither; the values are those of
# en50318-2mass.yaml). Everything else is benchmark-3mass.yaml.
variant_of: benchmark-3mass.yaml
name: Benchmark 3-mass pantograph (55 m set), 3D head
strips:
  - name: head
    x_offset: 0 m
    length: {value: 1.1 m, provenance: assumed, source: "working length of a typical high-speed strip (1.0-1.2 m)"}
horns:
  bow_width: {value: 1.95 m, provenance: secondary, source: "1 950 mm pantograph head (TSI Energy, Regulation (EU) 1301/2014, 4.2.9.2; secondary)"}
  drop: {value: 0.2 m, provenance: assumed, source: "fall of the horn from strip end to tip, typical bow drawing"}
