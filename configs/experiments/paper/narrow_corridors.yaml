# Paper experiment 3: narrow, irregular passages a little wider than the robot.
name: narrow_corridors
description: "Narrow corridors: a zig-zag passage 0.7 m between the walls with a few unseen boxes (TurtleBot3)."
guidance_note: "`route` — OMPL RRT* on the prior layer (the passage without the unseen boxes); surrogate guidance, not GNM/ViNT/NoMaD."
seed: 13017         # evaluation trials: every reported table; no tuning ever ran on them
tuning_seed: 301     # tuning trials: tube width, camera pitch and fixed_scale were chosen on these
trials: 50
time_limit: 120
robot: {extends: ../../robots/turtlebot3_pitched.yaml}
scene: {extends: ../../scenes/narrow_corridors.yaml}
mission: {start: [0.0, 0.0, 0.0], goal: [9.5, 0.0], goal_tolerance: 0.3, success: goal}
methods:
  baseline: {label: "Baseline (guidance + PD)", extends: ../../methods/baseline.yaml,
             pipeline: {guidance: &guidance {plugin: route, waypoints: 8, spacing: 0.25, clearance_margin: 0.03, max_iterations: 20000, planning_time: 60}}}
  guidance_mpc: {label: "Guidance + MPC (control)", extends: ../../methods/guidance_mpc.yaml, pipeline: {guidance: *guidance}}
  saferpath: {label: SaferPath, extends: ../../methods/saferpath_narrow.yaml, pipeline: {guidance: *guidance}}
  saferpath_memory: {label: "SaferPath + memory (octomap)", extends: ../../methods/saferpath_narrow_memory.yaml, pipeline: {guidance: *guidance}}
