# yaml_filename given relative: taken from this file's folder (as $(dirname)/...),
# not from wherever alphanav was started. The talker and listener end the run.
components:
  - type: map_server
    parameters: [{yaml_filename: ../../sim/corridor.yaml}]
  - type: talker
    parameters: [{period: 0.05}]
  - type: listener
    parameters: [{expected_count: 3}]
