# Do the sim-trained models really navigate? The corridor of scenes A and B without unseen
# obstacles: each model with its upstream PD controller, tracked by the MPC (control), and SaferPath on it; goal at 10 m (target: >= 90 % for the model alone).
name: learned_free_corridor
description: "Sim-trained GNM, ViNT and NoMaD alone in the obstacle-free corridor (TurtleBot3, pitched camera)."
guidance_note: "sim-trained GNM, ViNT, NoMaD (models/sim/*/manifest.json: trained on configs/datasets/sim_nav.yaml, no paper scene and no zig-zag corridor in the data) on a topomap recorded per trial on the prior layer."
seed: 15017
tuning_seed: 501
# The world has nothing random (no randomisers): trials differ only in the plugins' seeds, and
# GNM, PD and MPC are deterministic, so its trials repeat one case; 10 show that they do.
trials: 10
time_limit: 90
robot: {extends: ../../../robots/turtlebot3_pitched.yaml}
scene: {extends: ../../../scenes/corridor_free.yaml}
mission: {start: [0.0, 0.0, 0.0], goal: [10.0, 0.0], goal_tolerance: 0.3, success: goal}
topomap: {recorder: {extends: ../../../methods/topomap_recorder.yaml}, spacing: 0.5}
methods:
  gnm_baseline: {label: "GNM (+ PD)", extends: ../../../methods/baseline_sim_models.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_gnm.yaml}}}
  gnm_mpc: {label: "GNM + MPC (control)", extends: ../../../methods/guidance_mpc.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_gnm.yaml}}}
  gnm_saferpath: {label: "SaferPath on GNM", extends: ../../../methods/saferpath.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_gnm.yaml}}}
  vint_baseline: {label: "ViNT (+ PD)", extends: ../../../methods/baseline_sim_models.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_vint.yaml}}}
  vint_mpc: {label: "ViNT + MPC (control)", extends: ../../../methods/guidance_mpc.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_vint.yaml}}}
  vint_saferpath: {label: "SaferPath on ViNT", extends: ../../../methods/saferpath.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_vint.yaml}}}
  nomad_baseline: {label: "NoMaD (+ PD)", extends: ../../../methods/baseline_sim_nomad.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml}}}
  nomad_mpc: {label: "NoMaD + MPC (control)", extends: ../../../methods/guidance_mpc.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml}}}
  nomad_saferpath: {label: "SaferPath on NoMaD", extends: ../../../methods/saferpath.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml}}}
