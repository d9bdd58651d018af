# yaml-language-server: $schema=../simulation.schema.json
# How long a run lasts: a distance travelled (m) or, as here, a duration (s).
catenary: en50318-2002
pantographs:
  - {model: en50318-2mass, start: 10 m}
speed: 250 km/h
duration: 5 s
