# SaferPath-narrow (the robot's own width as the tube) with the metric memory of
# methods/saferpath_memory.yaml: for the narrow corridors and the ablation.
extends: saferpath_narrow.yaml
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
