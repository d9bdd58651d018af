# yaml-language-server: $schema=../../pantocat/schemas/pantograph.schema.json
# Generic high-speed single-arm pantograph, multibody, with bushings between the strips and their
# spring boxes (issue 12). The same linkage, head and values as generic-highspeed-multibody.yaml
# (its header explains the geometry); each strip rides on a carrier (spring-box plunger and strip
# seat, 0.4 kg) through a rubber bushing:  bow --[spring box 3500 N/m]-- carrier --[bushing]-- strip.
# Bushing values (assumed, docs/multibody-pantograph.md "Bushings between strips and head suspension"):
# k_b = 5e4 N/m puts the 1.8 kg strip on the bushing (carrier held) at sqrt(k_b/m)/2pi = 26.5 Hz, above
# the pantograph's modes below 20 Hz, and in series with the spring box it adds 1/k_b = 7 % to the
# spring box's compliance (3500 N/m -> 3272 N/m); c_b = 100 N s/m is a loss factor w c_b / k_b = 0.33
# at 26.5 Hz, a well-damped (filled) elastomer. Not a real product: every value is `assumed`.
# A variant of generic-highspeed-multibody.yaml (docs/multibody-pantograph.md, "Variants"): only the
# strips' bushings differ.
variant_of: generic-highspeed-multibody.yaml
name: Generic high-speed single-arm pantograph with strip bushings (multibody)
head:
  strips:
    - name: front
      bushing: &bushing   # rubber elements between the spring-box plunger and the strip carrier
        stiffness: {value: 5.0e4 N/m, provenance: assumed, source: "chosen: 1.8 kg strip on it at 26.5 Hz (above the pantograph's modes below 20 Hz), 7 % of the 3500 N/m spring box's compliance in series"}
        damping: {value: 100 N*s/m, provenance: assumed, source: "loss factor w c / k = 0.33 at 26.5 Hz: a well-damped (filled) elastomer; natural rubber would be ~0.1"}
        carrier_mass: {value: 0.4 kg, provenance: assumed, source: "spring-box plunger and strip seat moving with the suspension"}
    - name: rear
      bushing: *bushing
