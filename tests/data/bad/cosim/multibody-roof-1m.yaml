# The generic multibody pantograph on a 1 m roof: its working range (1.0-2.5 m above the roof)
# cannot reach a 5.3 m contact wire (simulation-cosim-validation-pantograph-out-of-reach.yaml).
variant_of: ../../../../models/pantographs/generic-highspeed-multibody.yaml
name: generic multibody on a 1 m roof
base:
  name: base
  roof_height: {value: 1.0 m, provenance: assumed, source: "broken on purpose: far below a car roof"}
  excitation: {amplitude: 0 m, frequency: 0 Hz}
