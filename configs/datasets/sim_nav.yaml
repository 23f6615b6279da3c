# Training data for the sim-trained GNM, ViNT and NoMaD (docs/models.md, "Training data"): an
# expert that knows every obstacle drives procedurally generated worlds; its camera frames and
# poses are written in visualnav-transformer's training layout.
#   build/bin/saferpath dataset generate configs/datasets/sim_nav.yaml --out data/sim_nav
# Held out entirely: the zig-zag corridor family (the learned experiments' held-out scene,
# configs/scenes/zigzag_boxes.yaml) and the paper's scenes (none of the families is a paper scene).
name: sim_nav
description: "Straight, L and T corridors, rooms, box and cylinder fields; zig-zag corridors held out."
seed: 20261217
trajectories: 720
families: [straight, l_turn, t_junction, room, box_field, cylinder_field]
held_out: [zigzag]
test_fraction: 0.1
min_frames: 12
contact_backoff: 1.0
time_limit: 150
# The level and the pitched TurtleBot3 camera, and everything between.
camera_pitch: [0.0, 0.4]
timing: {frame_rate: 2.0, control_rate: 10.0, physics_rate: 100.0}
robot: {extends: ../robots/turtlebot3.yaml}
# Route on the whole world (the dataset generator hands the expert every obstacle) with 0.15 m
# clearance beyond the footprint, tracked by the MPC; detours (noise injection) start about every
# 8 s, shift the waypoints up to 0.45 m sideways for 2 s (the robot turns 30-45 degrees off the
# route), and the expert recovers: the data show off-route, off-heading states and the way back.
expert:
  extends: ../methods/guidance_mpc.yaml
  pipeline:
    guidance: {plugin: route, waypoints: 8, spacing: 0.25, clearance_margin: 0.15, max_iterations: 4000,
               detour_rate: 0.12, detour_duration: 2.0, detour_offset: 0.45}
