# alphanav run params/costmap_demo.yaml
# A live costmap from recorded depth, viewable in any ROS 2 tool
# (`ros2 topic echo /costmap --qos-durability transient_local`, RViz Map
# display on /costmap): map_server serves the room, depth_player replays two
# rendered D435 frames (a box that moves) with the robot standing at
# (-1.5, 0) facing +x, and the costmap builder turns them into /costmap.
description: costmap from recorded depth over a static map
components:
  - type: map_server
    parameters:
      - {yaml_filename: $(dirname)/worlds/room.yaml}
  - type: depth_player
    parameters:
      - folder: $(dirname)/worlds/room_frames
        rate: 2.0
        publish_tf: true
        robot_pose: [-1.5, 0.0, 0.0]
  - type: costmap_builder
    parameters:
      - camera_mount: {xyz: [0.1, 0.0, 0.1], rpy: [0.0, 0.0, 0.0]}
        publish_frequency: 2.0
