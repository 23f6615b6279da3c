# Paper ablation: narrow corridors with the full method and one module removed at a time.
#   w/o TSM     mapper: none (everything free: the refiner sees no obstacle)
#   w/o MP-SVES refiner: ipopt (all constraints in a conventional NLP), with its measured
#               compute time delaying its commands, as on hardware; the same threshold and
#               tube as SaferPath, and the real-time budget of a 2 Hz planner (0.25 s CPU, 50
#               iterations per frame; unlimited, one trial takes ~5 min here and the suite hours)
#   w/o Em      supervisor: passthrough (infeasible refinements are executed anyway)
name: ablation
description: "Ablation on the narrow corridors: SaferPath without TSM, without MP-SVES (Ipopt), without the Emergency Indicator."
guidance_note: "`route` — OMPL RRT* on the prior layer; surrogate guidance, not GNM/ViNT/NoMaD."
seed: 14017         # evaluation trials: every reported table; no tuning ever ran on them
tuning_seed: 401     # tuning trials: tube width, camera pitch and fixed_scale were chosen on these
trials: 50
time_limit: 120
robot: {extends: ../../robots/turtlebot3_pitched.yaml}
scene: {extends: ../../scenes/narrow_corridors.yaml}
mission: {start: [0.0, 0.0, 0.0], goal: [9.5, 0.0], goal_tolerance: 0.3, success: goal}
methods:
  saferpath: {label: SaferPath, extends: ../../methods/saferpath_narrow.yaml,
              pipeline: {guidance: &guidance {plugin: route, waypoints: 8, spacing: 0.25, clearance_margin: 0.03, max_iterations: 20000, planning_time: 60}}}
  wo_tsm: {label: "w/o TSM", extends: ../../methods/saferpath_narrow.yaml, pipeline: {guidance: *guidance, mapper: none}}
  wo_mp_sves: {label: "w/o MP-SVES (Ipopt)", extends: ../../methods/saferpath_narrow.yaml,
               pipeline: {guidance: *guidance, refiner: {plugin: ipopt, threshold: -0.1, tube_width: 0.3, max_cpu_time: 0.25, max_iterations: 50}}, latency: {model: measured}}
  wo_em: {label: "w/o Em", extends: ../../methods/saferpath_narrow.yaml, pipeline: {guidance: *guidance, supervisor: passthrough}}
