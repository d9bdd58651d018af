# problem: two cases of one name
# expect: cases
# command: sweep
name: bad
simulation: ../../../studies/en50318-300kmh-fast.yaml
cases:
- name: a
  parameters:
    speed: 200 km/h
- name: a
  parameters:
    speed: 250 km/h
