# yaml-language-server: $schema=../pantograph.schema.json
# A multibody pantograph is long to write (docs/multibody-pantograph.md): start from a shipped one
# and change what differs. Lists of named items merge by name; 'key: null' removes a key.
variant_of: generic-highspeed-multibody
name: Example variant, heavier strips
head:
  strips:
    - name: front
      mass: {value: 2.2 kg, provenance: assumed, source: "example"}
    - name: rear
      mass: {value: 2.2 kg, provenance: assumed, source: "example"}
