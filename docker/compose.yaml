# docker compose -f docker/compose.yaml up            # the robot
# docker compose -f docker/compose.yaml --profile sim up sim   # the simulated demo, anywhere
services:
  alphanav:
    image: alphanav:latest
    build: {context: .., dockerfile: docker/Dockerfile}
    network_mode: host        # DDS discovery on the robot's network (ROS_AUTOMATIC_DISCOVERY_RANGE)
    ipc: host                 # Fast DDS shared memory between containers; all of them run as uid 1000
    user: "1000:1000"
    devices:
      - /dev/gpiochip0:/dev/gpiochip0   # the TB6612 and the IR sensors (gpiochip4 on a Pi 5)
    group_add: ["${GPIO_GID:-997}"]     # the host's gpio group: getent group gpio
    volumes:
      - ../params:/opt/alphanav/params:ro
    environment:
      ROS_DOMAIN_ID: "${ROS_DOMAIN_ID:-0}"
      ROS_AUTOMATIC_DISCOVERY_RANGE: "${ROS_AUTOMATIC_DISCOVERY_RANGE:-SUBNET}"
      # The ROS 2 graph to speak, as the other ROS 2 nodes here (the realsense service is Humble):
      ROS_DISTRO: "${ROS_DISTRO:-humble}"
      # UDP-only fallback when shared memory fails across containers (different uids, no ipc: host):
      # FASTRTPS_DEFAULT_PROFILES_FILE: /opt/alphanav/params/fastdds_udp_only.xml
    command: ["run", "/opt/alphanav/params/alphabot2.yaml"]
    restart: unless-stopped
    depends_on: [realsense]

  realsense:
    # The ROS 2 RealSense driver; our costmap builder subscribes to its depth topic.
    image: ${REALSENSE_IMAGE:-ros:humble-ros-base}
    profiles: ["realsense"]
    network_mode: host
    ipc: host
    privileged: true          # USB access for librealsense
    volumes: ["/dev/bus/usb:/dev/bus/usb"]
    environment:
      ROS_DOMAIN_ID: "${ROS_DOMAIN_ID:-0}"
      ROS_AUTOMATIC_DISCOVERY_RANGE: "${ROS_AUTOMATIC_DISCOVERY_RANGE:-SUBNET}"
    command: >
      bash -c "apt-get update && apt-get install -y ros-humble-realsense2-camera &&
               ros2 launch realsense2_camera rs_launch.py enable_color:=false depth_module.profile:=640x480x15"
    restart: unless-stopped

  sim:
    image: alphanav:latest
    profiles: ["sim"]
    environment:
      ROS_AUTOMATIC_DISCOVERY_RANGE: LOCALHOST
    command: ["run", "/opt/alphanav/params/sim_demo.yaml"]
