# Paper Table I, scene B with learned guidance: each sim-trained model with its
# upstream PD controller (the paper's baseline), tracked by the MPC (control), and SaferPath on it.
# Same scene, seeds and robot as ../unseen_obstacles_b.yaml.
# `*_saferpath_memory`: the same SaferPath with the metric memory (the `octomap` mapper around its TSM;
# docs/results.md, "Metric memory with OctoMap"), paired with SaferPath on the same model.
# `nomad_saferpath_safest`: SaferPath on NoMaD refining the safest of its samples on each frame's
# score field (`sample_choice: safest`, beyond the official code, which takes sample 0).
name: learned_unseen_obstacles_b
description: "Table I, scene B: unseen boxes along the sides and obstacles in the middle; sim-trained GNM, ViNT, NoMaD (TurtleBot3, pitched camera)."
guidance_note: "sim-trained GNM, ViNT, NoMaD (models/sim/*/manifest.json: trained on configs/datasets/sim_nav.yaml, no paper scene and no zig-zag corridor in the data) on a topomap recorded per trial on the prior layer."
seed: 11027
tuning_seed: 102
trials: 50
time_limit: 90
robot: {extends: ../../../robots/turtlebot3_pitched.yaml}
scene: {extends: ../../../scenes/corridor_b.yaml}
mission: {start: [0.0, 0.0, 0.0], goal: [10.0, 0.0], goal_tolerance: 0.3, success: goal}
topomap: {recorder: {extends: ../../../methods/topomap_recorder.yaml}, spacing: 0.5}
methods:
  gnm_baseline: {label: "GNM (+ PD)", extends: ../../../methods/baseline_sim_models.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_gnm.yaml}}}
  gnm_mpc: {label: "GNM + MPC (control)", extends: ../../../methods/guidance_mpc.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_gnm.yaml}}}
  gnm_saferpath: {label: "SaferPath on GNM", extends: ../../../methods/saferpath.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_gnm.yaml}}}
  gnm_saferpath_memory: {label: "SaferPath + memory on GNM", extends: ../../../methods/saferpath_memory.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_gnm.yaml}}}
  vint_baseline: {label: "ViNT (+ PD)", extends: ../../../methods/baseline_sim_models.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_vint.yaml}}}
  vint_mpc: {label: "ViNT + MPC (control)", extends: ../../../methods/guidance_mpc.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_vint.yaml}}}
  vint_saferpath: {label: "SaferPath on ViNT", extends: ../../../methods/saferpath.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_vint.yaml}}}
  vint_saferpath_memory: {label: "SaferPath + memory on ViNT", extends: ../../../methods/saferpath_memory.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_vint.yaml}}}
  nomad_baseline: {label: "NoMaD (+ PD)", extends: ../../../methods/baseline_sim_nomad.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml}}}
  nomad_mpc: {label: "NoMaD + MPC (control)", extends: ../../../methods/guidance_mpc.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml}}}
  nomad_saferpath: {label: "SaferPath on NoMaD", extends: ../../../methods/saferpath.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml}}}
  nomad_saferpath_safest: {label: "SaferPath on NoMaD, safest sample", extends: ../../../methods/saferpath.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml, sample_choice: safest}}}
