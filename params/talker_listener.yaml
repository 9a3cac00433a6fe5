# alphanav run params/talker_listener.yaml
# A talker and a listener composed in one process, on std_msgs/String /chatter.
# From another shell `ros2 topic echo /chatter` (any ROS 2 distro, same
# ROS_DOMAIN_ID and ROS_AUTOMATIC_DISCOVERY_RANGE) sees the same messages.
description: talker + listener demo
components:
  - type: talker
    name: talker
    parameters:
      - talker_listener.params.yaml
  - type: listener
    name: listener
