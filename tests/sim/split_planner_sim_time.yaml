# split_planner.yaml for a run at time_scale > 1: this process takes its node
# time from the simulator's /clock (use_sim_time), so the costmap's stamps are
# fresh to it however much later it started.
description: planner_server for the split sim demo, on /clock
use_sim_time: true
components:
  - type: planner_server
    parameters:
      - {algorithm: dstar_lite, policy: diff, costmap_timeout: 1.0}
