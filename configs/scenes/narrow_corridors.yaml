# Narrow, irregular passages (paper experiment 3): a zig-zag corridor 0.8 m between wall centre
# lines (0.7 m between the faces: a little more than twice the 0.3 m robot), known beforehand
# (prior), with a few unseen boxes narrowing it further.
name: narrow_corridors
floor: {colour: [150, 140, 125], checker_colour: [120, 112, 100], checker_size: 0.5}
sky_colour: [185, 205, 230]
walls:
  - {points: [[-1, 0.4], [2, 0.4], [3.5, 1.9], [6, 1.9], [7.5, 0.4], [10, 0.4]], thickness: 0.1, height: 1.2,
     colour: [215, 210, 195]}
  - {points: [[-1, -0.4], [2.33, -0.4], [3.83, 1.1], [5.67, 1.1], [7.17, -0.4], [10, -0.4]], thickness: 0.1,
     height: 1.2, colour: [215, 210, 195]}
  - {points: [[-1, -0.4], [-1, 0.4]], thickness: 0.1, height: 1.2, colour: [215, 210, 195]}
randomisers:
  - {kind: box, count: 2, region: [[0.5, -0.35], [9.5, 1.85]], size_x: [0.15, 0.25], size_y: [0.15, 0.25],
     height: [0.4, 0.8], min_spacing: 1.5, keep_clear: [{centre: [0, 0], radius: 0.8}, {centre: [9.5, 0], radius: 0.8}],
     colour: [190, 70, 50], layer: unseen}
