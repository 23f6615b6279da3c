# Dense unstructured field (paper experiment 2): the robot starts in the middle of a 10 m x 10 m
# field of boxes and cylinders; nothing is known beforehand (all unseen). Success: leave the
# field (|x|, |y| > 5 m).
name: dense_field
floor: {colour: [140, 150, 120], checker_colour: [115, 125, 100], checker_size: 0.5}
sky_colour: [185, 205, 230]
randomisers:
  - {kind: cylinder, count: 30, region: [[-5, -5], [5, 5]], radius: [0.1, 0.25], height: [0.5, 1.2], min_spacing: 0.7,
     keep_clear: [{centre: [0, 0], radius: 1.0}], colour: [110, 80, 60], layer: unseen}
  - {kind: box, count: 15, region: [[-5, -5], [5, 5]], size_x: [0.3, 0.6], size_y: [0.3, 0.6], height: [0.4, 1.0],
     min_spacing: 0.7, keep_clear: [{centre: [0, 0], radius: 1.0}], colour: [150, 90, 60], layer: unseen}
