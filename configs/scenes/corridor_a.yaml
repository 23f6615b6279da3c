# Unseen obstacles, scene A (paper experiment 1): the example corridor with its unseen boxes
# allowed in toward the centre line, so that some of them reach into the route the guidance
# planned without them: every box lies wholly inside its side's region, whose inner edge is
# 0.1 m from the centre line (the robot's radius is 0.15 m). Start and goal stay clear.
extends: example_corridor.yaml
name: corridor_a
randomisers:
  - {kind: box, count: 3, region: [[1.0, 0.1], [9.5, 1.15]], size_x: [0.3, 0.5], size_y: [0.3, 0.5], height: [0.4, 0.9],
     min_spacing: 0.8, keep_clear: [{centre: [0, 0], radius: 0.6}, {centre: [10, 0], radius: 0.6}],
     colour: [190, 70, 50], layer: unseen}
  - {kind: box, count: 3, region: [[1.0, -1.15], [9.5, -0.1]], size_x: [0.3, 0.5], size_y: [0.3, 0.5], height: [0.4, 0.9],
     min_spacing: 0.8, keep_clear: [{centre: [0, 0], radius: 0.6}, {centre: [10, 0], radius: 0.6}],
     colour: [60, 110, 170], layer: unseen}
