# The sim demo's planner_server on its own (see split_world.yaml).
description: planner_server for the split sim demo
components:
  - type: planner_server
    parameters:
      - {algorithm: dstar_lite, policy: diff, costmap_timeout: 1.0}
