# depth_player on a folder of 8-bit PNGs: refused at start (it played them as millimetres).
components:
  - type: depth_player
    parameters:
      - {folder: $(dirname)/8bit_frames, camera_info_yaml: $(dirname)/../../../params/cameras/d435_640x480.yaml}
