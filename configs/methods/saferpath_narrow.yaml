# SaferPath for passages only a little wider than the robot (narrow_corridors, the ablation):
# the tube is the robot's own width (no margin) instead of saferpath.yaml's 7.5 cm each side. In the 0.7 m
# zig-zag passage a 0.45 m tube leaves 2 px of image distance to the walls 2 m ahead, so the
# refiner shrinks every guidance to a crawl or finds none. Measured (8 paired trials, route
# guidance): narrow_corridors 38 % success with 0.3 m, 0 % with 0.4 m; unseen_obstacles_b
# (16 trials) 6 % with 0.3 m, 56 % with 0.45 m — the tube margin is a per-environment choice.
extends: saferpath.yaml
pipeline:
  refiner: {tube_margin: 0.0}
