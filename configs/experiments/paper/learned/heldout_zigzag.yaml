# The held-out scene family: zig-zag corridors (configs/scenes/zigzag_boxes.yaml), a family the
# training data never contained, with one unseen box on each straight stretch.
name: learned_heldout_zigzag
description: "Held-out family: zig-zag corridor with unseen boxes; sim-trained GNM, ViNT, NoMaD (TurtleBot3, pitched camera)."
guidance_note: "sim-trained GNM, ViNT, NoMaD (models/sim/*/manifest.json: trained on configs/datasets/sim_nav.yaml, no paper scene and no zig-zag corridor in the data) on a topomap recorded per trial on the prior layer."
seed: 16017
tuning_seed: 601
trials: 50
time_limit: 90
robot: {extends: ../../../robots/turtlebot3_pitched.yaml}
scene: {extends: ../../../scenes/zigzag_boxes.yaml}
mission: {start: [0.0, 0.0, 0.0], goal: [10.0, 0.0], goal_tolerance: 0.3, success: goal}
topomap: {recorder: {extends: ../../../methods/topomap_recorder.yaml}, spacing: 0.5}
methods:
  gnm_baseline: {label: "GNM (+ PD)", extends: ../../../methods/baseline_sim_models.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_gnm.yaml}}}
  gnm_saferpath: {label: "SaferPath on GNM", extends: ../../../methods/saferpath.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_gnm.yaml}}}
  vint_baseline: {label: "ViNT (+ PD)", extends: ../../../methods/baseline_sim_models.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_vint.yaml}}}
  vint_saferpath: {label: "SaferPath on ViNT", extends: ../../../methods/saferpath.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_vint.yaml}}}
  nomad_baseline: {label: "NoMaD (+ PD)", extends: ../../../methods/baseline_sim_nomad.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml}}}
  nomad_saferpath: {label: "SaferPath on NoMaD", extends: ../../../methods/saferpath.yaml, pipeline: {guidance: {extends: ../../../guidance/sim_nomad.yaml}}}
