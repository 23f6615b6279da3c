# Paper experiment 2: exploration without a goal in a dense field; the guidance is blind to
# obstacles (the role of NoMaD with its goal masked). Success: leave the field.
name: dense_exploration
description: "Dense exploration: leave a 10 m x 10 m field of unseen boxes and cylinders without a goal (TurtleBot3)."
guidance_note: "`explore` — goal-free forward arcs with correlated curvature, blind to obstacles; surrogate guidance, not NoMaD."
seed: 12017         # evaluation trials: every reported table; no tuning ever ran on them
tuning_seed: 201     # tuning trials: tube width, camera pitch and fixed_scale were chosen on these
trials: 50
time_limit: 120
robot: {extends: ../../robots/turtlebot3_pitched.yaml}
scene: {extends: ../../scenes/dense_field.yaml}
mission: {start: [0.0, 0.0, 0.0], success: leave_region, region: [-5.0, -5.0, 5.0, 5.0]}
methods:
  baseline: {label: "Baseline (guidance + PD)", extends: ../../methods/baseline.yaml,
             pipeline: {guidance: &guidance {plugin: explore, waypoints: 8, spacing: 0.25}}}
  guidance_mpc: {label: "Guidance + MPC (control)", extends: ../../methods/guidance_mpc.yaml, pipeline: {guidance: *guidance}}
  saferpath: {label: SaferPath, extends: ../../methods/saferpath.yaml, pipeline: {guidance: *guidance}}
  saferpath_memory: {label: "SaferPath + memory (octomap)", extends: ../../methods/saferpath_memory.yaml, pipeline: {guidance: *guidance}}
