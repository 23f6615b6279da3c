# A short experiment used by the tests and the demo: the example corridor (unseen boxes on
# both sides), guidance planned with OMPL on the corridor as it was before the boxes were added
# (the prior layer), baseline against SaferPath.
name: smoke_corridor
description: Example corridor with unseen boxes; the guidance was planned on the corridor without them.
guidance_note: "`route` — OMPL RRT* on the prior layer (the scene without its unseen obstacles); surrogate guidance, not GNM/ViNT/NoMaD."
seed: 7
tuning_seed: 1007     # the trials parameters may be tuned on (`run --seeds tuning`)
trials: 4
time_limit: 70
robot: {extends: ../robots/turtlebot3_pitched.yaml}
scene: {extends: ../scenes/example_corridor.yaml}
mission: {start: [0.0, 0.0, 0.0], goal: [10.0, 0.0], goal_tolerance: 0.3, success: goal}
methods:
  baseline:
    label: Baseline (guidance + PD)
    extends: ../methods/baseline.yaml
    pipeline:
      guidance: &route {plugin: route, waypoints: 8, spacing: 0.25, planning_time: 60}
  saferpath:
    label: SaferPath
    extends: ../methods/saferpath.yaml
    pipeline:
      guidance: *route
