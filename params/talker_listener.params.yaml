# ROS 2 parameter file (loads unchanged with `ros2 run ... --ros-args --params-file`).
talker:
  ros__parameters:
    period: 1.0
    message: Hello World
