# Paper ablation: narrow corridors with the full method and one module removed at a time, every
# row under the same latency model (none: compute time does not delay commands, and solver time
# limits do not bind, only iteration budgets; ablation_measured.yaml is the same table with
# every row's compute time delaying its commands, as on hardware).
#   guidance + MPC  the control row: the same tracker, no mapper, refiner or supervisor
#   w/o TSM         mapper: none (everything free: the refiner sees no obstacle)
#   w/o MP-SVES     refiner: ipopt — the paper's conventional solver (all constraints in a
#                   control-horizon NLP), set up as fairly as MP-SVES (the same threshold,
#                   search margin, candidate verification, forward reach and tube; a safe start
#                   beside the guidance start; warm starts), with the per-frame budget of a
#                   2 Hz planner (50 iterations); ablation_uncapped.yaml runs it once more with
#                   Ipopt's own cap (3000 iterations), to separate "cannot solve" from "too slow"
#   w/o MP-SVES (SLSQP)  scaling_nlp: MP-SVES's own problem J(W) with a gradient solver (NLopt
#                   SLSQP, 50 evaluations per start), multi-started from MP-SVES's particle means
#   w/o Em          supervisor: passthrough (infeasible refinements are executed anyway)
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
  guidance_mpc: {label: "Guidance + MPC (control)", extends: ../../methods/guidance_mpc.yaml, pipeline: {guidance: *guidance}}
  wo_tsm: {label: "w/o TSM", extends: ../../methods/saferpath_narrow.yaml, pipeline: {guidance: *guidance, mapper: none}}
  wo_mp_sves: {label: "w/o MP-SVES (Ipopt, 50 iterations)", extends: ../../methods/saferpath_narrow.yaml,
               pipeline: {guidance: *guidance, refiner: {plugin: ipopt, threshold: -0.1, tube_margin: 0.0, max_solve_time: 0.25, max_iterations: 50,
                                                     min_forward_from: blind_zone, min_forward_length: 0.25}}}
  wo_mp_sves_slsqp: {label: "w/o MP-SVES (SLSQP on J(W))", extends: ../../methods/saferpath_narrow.yaml,
               pipeline: {guidance: *guidance, refiner: {plugin: scaling_nlp, solver: slsqp, threshold: -0.1, tube_margin: 0.0,
                                                         min_forward_from: blind_zone, min_forward_length: 0.25}}}
  wo_em: {label: "w/o Em", extends: ../../methods/saferpath_narrow.yaml, pipeline: {guidance: *guidance, supervisor: passthrough}}
  with_memory: {label: "with memory (octomap)", extends: ../../methods/saferpath_narrow_memory.yaml, pipeline: {guidance: *guidance}}
