# a variant whose change is misspelt: the merged model has a key the reader does not know
variant_of: generic-highspeed-multibody
head:
  stripz: []
