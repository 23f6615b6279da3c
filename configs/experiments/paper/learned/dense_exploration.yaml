# Paper Table II with learned guidance: NoMaD undirected (goal masked, mode explore) must leave a
# 10 m x 10 m field of unseen boxes and cylinders; alone (PD), tracked by the MPC, and with SaferPath.
name: learned_dense_exploration
description: "Table II, dense exploration; sim-trained NoMaD in explore mode (TurtleBot3, pitched camera)."
guidance_note: "sim-trained NoMaD (models/sim/*/manifest.json: trained on configs/datasets/sim_nav.yaml, no paper scene and no zig-zag corridor in the data); goal masked (explore)."
seed: 12017
tuning_seed: 201
trials: 50
time_limit: 120
robot: {extends: ../../../robots/turtlebot3_pitched.yaml}
scene: {extends: ../../../scenes/dense_field.yaml}
mission: {start: [0.0, 0.0, 0.0], success: leave_region, region: [-5.0, -5.0, 5.0, 5.0]}
methods:
  nomad_baseline: {label: "NoMaD explore (+ PD)", extends: ../../../methods/baseline_sim_nomad.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml, mode: explore}}}
  nomad_mpc: {label: "NoMaD explore + MPC (control)", extends: ../../../methods/guidance_mpc.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml, mode: explore}}}
  nomad_saferpath: {label: "SaferPath on NoMaD explore", extends: ../../../methods/saferpath.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml, mode: explore}}}
  nomad_saferpath_safest: {label: "SaferPath on NoMaD explore, safest sample", extends: ../../../methods/saferpath.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml, mode: explore, sample_choice: safest}}}
