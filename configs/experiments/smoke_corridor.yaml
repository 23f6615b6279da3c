# A short experiment used by the tests and the demo: the example corridor (unseen boxes on
# both sides), a fixed route along its centre line, baseline against SaferPath.
name: smoke_corridor
description: Example corridor with unseen boxes; the guidance is a fixed route down the centre line.
guidance_note: "`fixed` route along the corridor's centre line (configured waypoints) — a surrogate, not GNM/ViNT/NoMaD."
seed: 7
trials: 4
time_limit: 70
robot: {extends: ../robots/turtlebot3.yaml}
scene: {extends: ../scenes/example_corridor.yaml}
mission: {start: [0.0, 0.0, 0.0], goal: [10.0, 0.0], goal_tolerance: 0.3, success: goal}
methods:
  baseline:
    label: Baseline (guidance + PD)
    extends: ../methods/baseline.yaml
    pipeline:
      guidance: &route {plugin: fixed, frame: odom, horizon: 8, dt: 1.0,
                        waypoints: [[0.25, 0], [0.5, 0], [0.75, 0], [1, 0], [1.25, 0], [1.5, 0], [1.75, 0], [2, 0], [2.25, 0], [2.5, 0], [2.75, 0], [3, 0], [3.25, 0], [3.5, 0], [3.75, 0], [4, 0], [4.25, 0], [4.5, 0], [4.75, 0], [5, 0], [5.25, 0], [5.5, 0], [5.75, 0], [6, 0], [6.25, 0], [6.5, 0], [6.75, 0], [7, 0], [7.25, 0], [7.5, 0], [7.75, 0], [8, 0], [8.25, 0], [8.5, 0], [8.75, 0], [9, 0], [9.25, 0], [9.5, 0], [9.75, 0], [10, 0]]}
  saferpath:
    label: SaferPath
    extends: ../methods/saferpath.yaml
    pipeline:
      guidance: *route
