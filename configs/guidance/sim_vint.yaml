# The sim-trained ViNT (models/sim/vint: docs/models.md section 9) as a guidance block:
# `guidance: {extends: ../../guidance/sim_vint.yaml}`. It navigates on the topomap the experiment
# records per trial (its `topomap:` section). Trained with waypoint_spacing 2 on 2 Hz frames:
# context frames 2 camera frames apart, one model unit = 2 x 0.1042 m, one waypoint per second.
plugin: vint
model: ../../models/sim/vint/model.onnx
context_stride: 2
metric_scale: 0.2083
nominal_speed: 0.2083
# Nodes searched around the closest one: 2 (upstream deployment 4) — each node is one network call
# per frame, and nodes here are 0.5 m apart (docs/models.md section 9).
radius: 2
# The goal counts as reached when the goal node itself is within one step (0.2 m), not already
# when the node before it is (upstream): topomap nodes are 0.5 m apart here.
goal_threshold: 1.0
