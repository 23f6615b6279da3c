# Uses the example's plugins (found through SAFERPATH_PLUGIN_PATH or plugin_paths:) with the
# built-in ones: the guidance runs straight ahead along a wall that is too close on the right,
# and lateral_shift moves it left until the robot's tube clears the wall.
#   SAFERPATH_PLUGIN_PATH=build/plugins saferpath dry-run pipeline.yaml
robot: {extends: ../../configs/robots/turtlebot3.yaml}
plugin_paths: [build/plugins]
pipeline:
  guidance: {plugin: fixed, waypoints: [[0.5, 0.0], [1.0, 0.0], [1.5, 0.0], [2.0, 0.0]], dt: 1.0}
  mapper: {plugin: wall, side: right, distance: 0.05}
  refiner: {plugin: lateral_shift, threshold: -0.05, step: 0.05}
  supervisor: passthrough
  tracker: pd
