catenary: en50318-2002
pantographs: [{model: en50318-2mass, start: 10 m}
speed: 250 km/h
