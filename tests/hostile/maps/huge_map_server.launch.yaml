# map_server on a 120-byte PGM whose header says 20000x20000: refused before allocating.
components:
  - type: map_server
    parameters: [{yaml_filename: $(dirname)/huge_header.yaml}]
