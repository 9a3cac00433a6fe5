# A corridor: free x in [-2.5, 2.5] m, y in [-0.5, 0.5] m; one box across it closes the only way.
image: corridor.pgm
resolution: 0.05
origin: [-2.6, -0.6, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
