# The SaferPath method: TSM (ground-truth depth as relative inverse depth) + MP-SVES +
# Emergency Indicator + MPC, on whatever guidance the experiment gives it (`guidance:` is
# set by the experiment). Extend it and override one stage for an ablation.
pipeline:
  # A fixed pixel scale instead of the official per-frame maximum: in corridors the large
  # obstacle and sky regions set that maximum and squash every free-space score toward 0, so a
  # fixed threshold would mean a different clearance in every frame (docs/algorithms.md).
  mapper: {plugin: tsm, depth: sim_depth, normalisation: fixed_scale, distance_scale: 20}
  # The tube: the robot's width plus 7.5 cm each side for tracking error (0.45 m for the
  # TurtleBot3, 0.55 m for the Go2), and delta = -0.1 (the refined trajectory keeps about 2.5 px
  # of image distance from obstacles).
  # A feasible refinement must reach 0.25 m beyond the nearest floor the camera sees (whatever
  # the robot's camera), so that shrinking the guidance into the blind zone is never "safe":
  # chosen on the tuning seeds of scene B and the narrow corridors on the three robots
  # (docs/results.md).
  refiner: {plugin: mp_sves, particles: 4, samples: 32, iterations: 10, threshold: -0.1, tube_margin: 0.075,
            min_forward_from: blind_zone, min_forward_length: 0.25}
  supervisor: emergency_indicator
  tracker: {plugin: mpc, horizon: 10, dt: 0.1}
