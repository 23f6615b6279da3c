# The paper's baseline for the sim-trained models: the model's guidance executed directly by the
# upstream PD controller, with no perception and no safety layer. Upstream's PD time constant is
# dt = 1 / RATE, the time between the model's waypoints in its training data; the sim-trained
# models (waypoint_spacing 2 on 2 Hz frames) predict one waypoint per second, so dt = 1.0 here
# (with baseline.yaml's 0.25 s, a 4 Hz model's value, the PD turns four times too hard on these
# waypoints and steers the robot into the wall within 3 m of the obstacle-free corridor).
extends: baseline.yaml
pipeline:
  tracker: {plugin: pd, dt: 1.0}
