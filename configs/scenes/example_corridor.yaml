# Example scene for the simulator (docs/simulator.md): a straight indoor corridor, 2.3 m wide
# between the wall faces, with a pillar known to the guidance (layer prior) and boxes added
# along both sides at deployment (layer unseen), drawn from the trial seed — the shape of the
# paper's "unseen obstacles, scene A". The start (0, 0) and the goal (10, 0) are kept clear.
name: example_corridor
floor: {colour: [150, 140, 125], checker_colour: [120, 112, 100], checker_size: 0.5}
sky_colour: [185, 205, 230]
walls:
  - points: [[-1, -1.2], [11, -1.2], [11, 1.2], [-1, 1.2]]
    closed: true
    thickness: 0.1
    height: 1.5
    colour: [215, 210, 195]
cylinders:
  - {centre: [5.0, 0.85], radius: 0.2, height: 1.5, colour: [90, 90, 110], layer: prior}
randomisers:
  - kind: box                     # along the left side
    count: 3
    region: [[1.0, 0.4], [9.5, 1.15]]
    size_x: [0.3, 0.5]
    size_y: [0.3, 0.5]
    height: [0.4, 0.9]
    min_spacing: 0.8
    keep_clear: [{centre: [0, 0], radius: 0.6}, {centre: [10, 0], radius: 0.6}]
    colour: [190, 70, 50]
    layer: unseen
  - kind: box                     # along the right side
    count: 3
    region: [[1.0, -1.15], [9.5, -0.4]]
    size_x: [0.3, 0.5]
    size_y: [0.3, 0.5]
    height: [0.4, 0.9]
    min_spacing: 0.8
    keep_clear: [{centre: [0, 0], radius: 0.6}, {centre: [10, 0], radius: 0.6}]
    colour: [60, 110, 170]
    layer: unseen
