# MP-SVES as the official SaferPath code runs it (docs/official-code.md §C): one Gaussian (P = 1) and no
# Stein repulsion (gamma = 0), K = 100 samples, N = 10 iterations, eta = 0.7, initial sigma 0.2,
# adaptive temperature max(0.02, range(J) / 10), the best feasible sample of the last
# iteration, no warm start, the official weights (Q = diag(100, 100, 50), MAP_WEIGHT 50,
# SMOOTHNESS_WEIGHT 5, CONSTRAINT_PENALTY 100, COST_THRESHOLD -0.08).
# Differences that remain on purpose: the scaling is in the robot frame (not world axes),
# headings follow the scaled geometry, every tube point uses the same threshold, and the
# softmax subtracts the minimum cost (docs/algorithms.md). With verify: false every feasible
# answer carries its unchecked claim, which the emergency indicator verifies itself.
#   refiner: {extends: ../refiners/mp_sves_official.yaml}
plugin: mp_sves
particles: 1
samples: 100
iterations: 10
step: 0.7
kernel_weight: 0.0
temperature: adaptive
min_temperature: 0.02
temperature_divisor: 10.0
initial_std: 0.2
max_variance: 100.0
scale_bounds: [-10.0, 10.0, -10.0, 10.0]
best_over: last_iteration
evaluate_means: false
warm_start: false
verify: false
threshold: -0.08
search_margin: 0.0
tracking_weights: [100.0, 100.0, 50.0]
safety_weight: 50.0
regularization_weight: 0.0
smoothness_weight: 5.0
penalty_weight: 100.0
tube_lateral_points: 3
tube_interpolation: 3
tube_first_pose: 1
