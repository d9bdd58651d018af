# a dimension that does not exist, a solver key misspelt, an output flag that is not true or false
catenary: en50318-2002
pantographs:
  - {model: en50318-2mass, start: 10 m}
speed: 250 km/h
dimensions: 4
solver:
  time_stepp: 1 ms
outputs:
  solution_file: maybe
