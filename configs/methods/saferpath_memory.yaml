# SaferPath with a metric memory (beyond the paper): the `octomap` mapper around the same TSM
# block as methods/saferpath.yaml remembers what the camera saw (ray-cleared OcTree, distance
# transform of the robot's height band), so the tube sees a box beside the robot after it has
# left the view. Its field is a metric clearance (score -1 at clearance_scale beyond the nearest
# occupied voxel's boundary) where the memory knows the floor, combined with the frame's TSM
# score (the larger of the two) inside the view; unobserved floor keeps the TSM's own policy
# (docs/algorithms.md, "Metric memory").
extends: saferpath.yaml
pipeline:
  mapper:
    plugin: octomap
    mapper: {plugin: tsm, depth: sim_depth, normalisation: fixed_scale, distance_scale: 20}
    # The refiner's threshold -0.1 then asks for 5 mm beyond the nearest occupied voxel's
    # boundary (on top of the tube's width), not the plugin default's 10 cm (clearance_scale 1 m):
    # chosen on the tuning seeds (16 trials each) of scene B and the narrow corridors, where
    # clearance_scale 1.0 / 0.5 / 0.3 / 0.15 / 0.05 gave 0 / 6 / 0 / 6 / 12 % (B) and
    # 0 (1.0) / 0 (0.3) / 25 (0.15) / 31 % (0.05) (narrow): with 10 cm the remembered walls of a
    # 0.7 m passage leave no feasible tube; 0.05 was best on both. docs/results.md, "Metric memory".
    clearance_scale: 0.05
