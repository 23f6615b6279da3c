# The sim-trained NoMaD (models/sim/nomad: docs/models.md section 9) as a guidance block, in
# navigate mode on the topomap the experiment records per trial. Trained with waypoint_spacing 1
# (upstream's) on 2 Hz frames: context frames one camera frame apart, one model unit = the data's
# 0.1042 m, the expert's 0.2083 m/s (waypoints 0.5 s apart).
plugin: nomad
model_dir: ../../models/sim/nomad
context_stride: 1
metric_scale: 0.1042
nominal_speed: 0.2083
# Nodes searched around the closest one: 2 (upstream deployment 4) — each node is one network call
# per frame, and nodes here are 0.5 m apart (docs/models.md section 9).
radius: 2
# The goal counts as reached when the goal node itself is within one step (0.2 m), not already
# when the node before it is (upstream): topomap nodes are 0.5 m apart here.
goal_threshold: 1.0
