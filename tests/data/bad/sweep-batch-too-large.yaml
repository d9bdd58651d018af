# problem: a batch of 1000 cases
# expect: batch
# command: sweep
name: bad
simulation: ../../../studies/en50318-300kmh-fast.yaml
batch: 1000
sweep:
  speed:
  - 200 km/h
