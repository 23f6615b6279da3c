# The paper's baseline for the sim-trained NoMaD: its guidance executed directly by the upstream
# PD controller. Upstream's PD time constant is dt = 1 / RATE, the time between the model's
# waypoints in its training data: the sim NoMaD (waypoint_spacing 1 on 2 Hz frames) predicts one
# waypoint every 0.5 s (the GNM, at spacing 2, one per second: baseline_sim_models.yaml).
extends: baseline.yaml
pipeline:
  tracker: {plugin: pd, dt: 0.5}
