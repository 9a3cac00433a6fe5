image_width: 640
image_height: 480
camera_name: [a, b]
camera_matrix: {rows: 3, cols: 3, data: [380, 0, 320, 0, 380, 240, 0, 0, 1]}
