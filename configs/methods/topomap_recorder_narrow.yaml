# The topomap recorder for passages barely wider than the robot (the narrow corridors): the
# route expert on the prior layer, driven by SaferPath's narrow configuration instead of the
# plain MPC, whose tracking error alone touches a wall of the 0.7 m zig-zag.
extends: saferpath_narrow.yaml
pipeline:
  guidance: {plugin: route, waypoints: 8, spacing: 0.25, clearance_margin: 0.03, max_iterations: 20000, planning_time: 60}
