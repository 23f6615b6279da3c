# Paper Table IV with learned guidance, on NoMaD in the narrow corridors: SaferPath, and SaferPath
# without TSM, without MP-SVES (the fair Ipopt refiner), without the Emergency Indicator; NoMaD with
# sample_choice first (official) and safest. Latency none in every row (../ablation.yaml).
name: learned_ablation
description: "Table IV ablation on sim-trained NoMaD in the narrow corridors (TurtleBot3, pitched camera)."
guidance_note: "sim-trained NoMaD (models/sim/*/manifest.json: trained on configs/datasets/sim_nav.yaml, no paper scene and no zig-zag corridor in the data) on a topomap recorded per trial on the prior layer."
seed: 14017
tuning_seed: 401
trials: 50
time_limit: 120
robot: {extends: ../../../robots/turtlebot3_pitched.yaml}
scene: {extends: ../../../scenes/narrow_corridors.yaml}
mission: {start: [0.0, 0.0, 0.0], goal: [9.5, 0.0], goal_tolerance: 0.3, success: goal}
topomap: {recorder: {extends: ../../../methods/topomap_recorder_narrow.yaml}, spacing: 0.5}
methods:
  saferpath: {label: "SaferPath (NoMaD, first sample)", extends: ../../../methods/saferpath_narrow.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml}}}
  nomad_mpc: {label: "NoMaD + MPC (control)", extends: ../../../methods/guidance_mpc.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml}}}
  wo_tsm: {label: "w/o TSM", extends: ../../../methods/saferpath_narrow.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml}, mapper: none}}
  wo_mp_sves: {label: "w/o MP-SVES (Ipopt, 50 iterations)", extends: ../../../methods/saferpath_narrow.yaml,
               pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml}, refiner: {plugin: ipopt, threshold: -0.1, tube_margin: 0.0, max_solve_time: 0.25, max_iterations: 50,
                                                      min_forward_from: blind_zone, min_forward_length: 0.25}}}
  wo_em: {label: "w/o Em", extends: ../../../methods/saferpath_narrow.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml}, supervisor: passthrough}}
  safest: {label: "SaferPath (NoMaD, safest sample)", extends: ../../../methods/saferpath_narrow.yaml,
           pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml, sample_choice: safest}}}
