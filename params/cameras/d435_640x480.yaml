# ROS camera_info YAML (camera_calibration_parsers format): a typical Intel
# RealSense D435 depth stream at 640x480 (shared/design/alphabot2.md); real
# units differ slightly: read your camera's CameraInfo.
image_width: 640
image_height: 480
camera_name: d435_depth
camera_matrix:
  rows: 3
  cols: 3
  data: [382.6, 0.0, 319.0, 0.0, 382.6, 246.3, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.0, 0.0, 0.0, 0.0, 0.0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [382.6, 0.0, 319.0, 0.0, 0.0, 382.6, 246.3, 0.0, 0.0, 0.0, 1.0, 0.0]
