# The TurtleBot3 of turtlebot3.yaml with its camera pitched 0.35 rad (20 deg) down — the robot of
# the simulated paper experiments. With the official level mount (pitch 0, 0.5 m high, vertical
# field of view +-27 deg) the camera never sees the floor within 0.98 m of the robot, and the TSM
# must guess that blind floor from the nearest one it sees (docs/algorithms.md, near-floor rule);
# pitched, the blind floor ends at 0.47 m. Measured on unseen_obstacles_b (16 paired trials,
# SaferPath, route guidance): level 31 % success, pitched 69 %. The official code ignores its
# configured pitch_angle (docs/official-code.md §D and §H), so the level mount is not evidence of a
# level camera on the paper's robots.
extends: turtlebot3.yaml
name: turtlebot3_pitched
camera: {pitch: 0.35}
