# Paper experiment 1, scene A: guidance planned on the original corridor; unseen boxes are
# added along the sides at deployment.
name: unseen_obstacles_a
description: "Unseen obstacles, scene A: boxes added along both sides of a corridor (TurtleBot3)."
guidance_note: "`route` — OMPL RRT* on the prior layer (the corridor without the unseen boxes); surrogate guidance, not GNM/ViNT/NoMaD."
seed: 11017         # evaluation trials: every reported table; no tuning ever ran on them
tuning_seed: 101     # tuning trials: tube width, camera pitch and fixed_scale were chosen on these
trials: 50
time_limit: 90
robot: {extends: ../../robots/turtlebot3_pitched.yaml}
scene: {extends: ../../scenes/corridor_a.yaml}
mission: {start: [0.0, 0.0, 0.0], goal: [10.0, 0.0], goal_tolerance: 0.3, success: goal}
methods:
  baseline: {label: "Baseline (guidance + PD)", extends: ../../methods/baseline.yaml,
             pipeline: {guidance: &guidance {plugin: route, waypoints: 8, spacing: 0.25, planning_time: 60}}}
  guidance_mpc: {label: "Guidance + MPC (control)", extends: ../../methods/guidance_mpc.yaml, pipeline: {guidance: *guidance}}
  saferpath: {label: SaferPath, extends: ../../methods/saferpath.yaml, pipeline: {guidance: *guidance}}
  saferpath_memory: {label: "SaferPath + memory (octomap)", extends: ../../methods/saferpath_memory.yaml, pipeline: {guidance: *guidance}}
