# The expert that records an experiment's topological maps (the experiment's `topomap:`
# section): `route` guidance planned on the prior layer (the world before the unseen obstacles
# were added), tracked by the MPC — what a person driving the robot once along the route to
# record the map would do. Nodes are the camera frames along the way.
extends: guidance_mpc.yaml
pipeline:
  guidance: {plugin: route, waypoints: 8, spacing: 0.25, planning_time: 60}
