# Paper Table III with learned guidance: the narrow zig-zag passage (0.7 m between the walls) with
# unseen boxes. SaferPath in its narrow-corridor configuration (../../../methods/saferpath_narrow.yaml).
# `*_saferpath_memory`: the same SaferPath with the metric memory (the `octomap` mapper around its TSM;
# docs/results.md, "Metric memory with OctoMap"), paired with SaferPath on the same model.
name: learned_narrow_corridors
description: "Table III, narrow corridors; sim-trained GNM, ViNT, NoMaD (TurtleBot3, pitched camera)."
guidance_note: "sim-trained GNM, ViNT, NoMaD (models/sim/*/manifest.json: trained on configs/datasets/sim_nav.yaml, no paper scene and no zig-zag corridor in the data) on a topomap recorded per trial on the prior layer."
seed: 13017
tuning_seed: 301
trials: 50
time_limit: 120
robot: {extends: ../../../robots/turtlebot3_pitched.yaml}
scene: {extends: ../../../scenes/narrow_corridors.yaml}
mission: {start: [0.0, 0.0, 0.0], goal: [9.5, 0.0], goal_tolerance: 0.3, success: goal}
topomap: {recorder: {extends: ../../../methods/topomap_recorder_narrow.yaml}, spacing: 0.5}
methods:
  gnm_baseline: {label: "GNM (+ PD)", extends: ../../../methods/baseline_sim_models.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_gnm.yaml}}}
  gnm_saferpath: {label: "SaferPath on GNM", extends: ../../../methods/saferpath_narrow.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_gnm.yaml}}}
  gnm_saferpath_memory: {label: "SaferPath + memory on GNM", extends: ../../../methods/saferpath_narrow_memory.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_gnm.yaml}}}
  vint_baseline: {label: "ViNT (+ PD)", extends: ../../../methods/baseline_sim_models.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_vint.yaml}}}
  vint_saferpath: {label: "SaferPath on ViNT", extends: ../../../methods/saferpath_narrow.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_vint.yaml}}}
  vint_saferpath_memory: {label: "SaferPath + memory on ViNT", extends: ../../../methods/saferpath_narrow_memory.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_vint.yaml}}}
  nomad_baseline: {label: "NoMaD (+ PD)", extends: ../../../methods/baseline_sim_nomad.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml}}}
  nomad_saferpath: {label: "SaferPath on NoMaD", extends: ../../../methods/saferpath_narrow.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml}}}
