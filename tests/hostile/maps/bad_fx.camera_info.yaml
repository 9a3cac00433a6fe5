image_width: 640
image_height: 480
camera_name: d435
camera_matrix: {rows: 3, cols: 3, data: [.inf, 0, 320, 0, 380, 240, 0, 0, 1]}
distortion_model: plumb_bob
