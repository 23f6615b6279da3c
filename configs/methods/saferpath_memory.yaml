# SaferPath with a metric memory (beyond the paper): the `octomap` mapper around the same TSM
# block as methods/saferpath.yaml remembers what the camera saw (ray-cleared OcTree, distance
# transform of the robot's height band), so the tube sees a box beside the robot after it has
# left the view. Its field is a metric clearance (a score of -0.1 = 0.1 m beyond the nearest
# occupied voxel's boundary) where the memory knows the floor, combined with the frame's TSM
# score (the larger of the two) inside the view; unobserved floor keeps the TSM's own policy
# (docs/algorithms.md, "Metric memory").
extends: saferpath.yaml
pipeline:
  mapper:
    plugin: octomap
    mapper: {plugin: tsm, depth: sim_depth, normalisation: fixed_scale, distance_scale: 20}
