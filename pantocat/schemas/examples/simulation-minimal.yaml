# yaml-language-server: $schema=../simulation.schema.json
# The least a simulation file needs: a line, a pantograph on it and a speed. Model files are found
# relative to this file, else by the name of a shipped model.
catenary: en50318-2002
pantographs:
  - {model: en50318-2mass, start: 10 m}
speed: 250 km/h
