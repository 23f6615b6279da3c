# The smallest pipeline that runs end to end: a fixed route in the odom frame, no perception,
# no refinement, no supervision, and the upstream PD controller.
robot: {extends: ../robots/turtlebot3.yaml}
seed: 1
pipeline:
  guidance:
    plugin: fixed
    frame: odom
    waypoints: [[0.25, 0.0], [0.5, 0.0], [0.75, 0.05], [1.0, 0.15], [1.25, 0.3], [1.5, 0.5], [1.75, 0.7], [2.0, 0.9]]
    horizon: 8
    dt: 1.0
  mapper: none
  refiner: passthrough
  supervisor: passthrough
  tracker: {plugin: pd, max_v: 0.2, max_w: 0.4}
