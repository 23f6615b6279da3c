# Unseen obstacles, scene B (paper experiment 1): the corridor of scene A with unseen boxes
# along both sides AND in the middle, where the guidance (planned without them) runs.
extends: example_corridor.yaml
name: corridor_b
randomisers:
  - {kind: box, count: 3, region: [[1.0, 0.4], [9.5, 1.15]], size_x: [0.3, 0.5], size_y: [0.3, 0.5], height: [0.4, 0.9],
     min_spacing: 0.8, keep_clear: [{centre: [0, 0], radius: 0.6}, {centre: [10, 0], radius: 0.6}],
     colour: [190, 70, 50], layer: unseen}
  - {kind: box, count: 3, region: [[1.0, -1.15], [9.5, -0.4]], size_x: [0.3, 0.5], size_y: [0.3, 0.5], height: [0.4, 0.9],
     min_spacing: 0.8, keep_clear: [{centre: [0, 0], radius: 0.6}, {centre: [10, 0], radius: 0.6}],
     colour: [60, 110, 170], layer: unseen}
  - {kind: cylinder, count: 2, region: [[2.0, -0.35], [8.5, 0.35]], radius: [0.12, 0.2], height: [0.5, 1.0],
     min_spacing: 0.5, keep_clear: [{centre: [0, 0], radius: 1.0}, {centre: [10, 0], radius: 1.0}],
     colour: [200, 160, 40], layer: unseen}
