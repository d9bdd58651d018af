# problem: a case faster than the wire's waves
# expect: sweep.speed
# command: sweep
name: bad
simulation: ../../../studies/en50318-300kmh-fast.yaml
sweep:
  speed:
  - 200 km/h
  - 500 km/h
