# The held-out scene family of the learned experiments: a zig-zag corridor (1.4 m between the
# wall centre lines: 45-degree bends up 1.5 m and back), a family the sim-trained models never saw
# (configs/datasets/sim_nav.yaml holds `zigzag` out), known beforehand (prior), with one unseen
# box on each of its three straight stretches.
name: zigzag_boxes
floor: {colour: [140, 150, 135], checker_colour: [110, 122, 104], checker_size: 0.6}
sky_colour: [190, 210, 235]
walls:
  - {points: [[-1.0, 0.75], [1.689, 0.75], [3.189, 2.25], [5.811, 2.25], [7.311, 0.75], [11.0, 0.75]],
     thickness: 0.1, height: 1.1, colour: [205, 195, 175]}
  - {points: [[-1.0, -0.75], [2.311, -0.75], [3.811, 0.75], [5.189, 0.75], [6.689, -0.75], [11.0, -0.75]],
     thickness: 0.1, height: 1.1, colour: [205, 195, 175]}
  - {points: [[-1.0, -0.75], [-1.0, 0.75]], thickness: 0.1, height: 1.1, colour: [205, 195, 175]}
randomisers:
  - {kind: box, count: 1, region: [[0.8, -0.6], [1.9, 0.6]], size_x: [0.25, 0.4], size_y: [0.25, 0.4],
     height: [0.4, 0.8], keep_clear: [{centre: [0, 0], radius: 0.8}], colour: [190, 70, 50], layer: unseen}
  - {kind: box, count: 1, region: [[3.9, 0.9], [5.1, 2.1]], size_x: [0.25, 0.4], size_y: [0.25, 0.4],
     height: [0.4, 0.8], colour: [60, 90, 180], layer: unseen}
  - {kind: box, count: 1, region: [[7.6, -0.6], [9.2, 0.6]], size_x: [0.25, 0.4], size_y: [0.25, 0.4],
     height: [0.4, 0.8], keep_clear: [{centre: [10, 0], radius: 0.8}], colour: [200, 160, 40], layer: unseen}
