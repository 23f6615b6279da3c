# SaferPath-narrow (the robot's own width as the tube) with the metric memory of
# methods/saferpath_memory.yaml: for the narrow corridors and the ablation.
extends: saferpath_narrow.yaml
pipeline:
  mapper:
    plugin: octomap
    mapper: {plugin: tsm, depth: sim_depth, normalisation: fixed_scale, distance_scale: 20}
