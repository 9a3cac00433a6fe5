# scripts/demo.sh until the simulator lands (issue sim-e2e): a real composition
# over Fast DDS — the talker publishes, the listener ends the run after 5.
description: talker + listener, 5 messages, then a clean exit
components:
  - type: talker
    parameters:
      - {period: 0.2, message: alphanav demo}
  - type: listener
    parameters:
      - {expected_count: 5}
