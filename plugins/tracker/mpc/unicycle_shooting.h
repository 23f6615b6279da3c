#pragma once
// Single-shooting model of the MPC: forward-Euler unicycle rollout over the 2K controls and
// the tracking cost with its analytic gradient (adjoint recursion) and exact Hessian.
//
// Everything here is in ONE frame, the robot frame at the current state: x0 = (0, 0, 0) and
// the reference poses are expressed in the same frame. Heading errors are always wrapped.

#include <array>
#include <vector>

#include "saferpath/geometry.h"

namespace saferpath::mpc {

// Diagonal weights of the MPC cost.
struct MpcWeights {  // the tracker's q, q_terminal, r, r_rate (its schema holds the defaults)
  std::array<double, 3> q{};           // stage state weight (x, y, theta), 1/m^2, 1/m^2, 1/rad^2
  std::array<double, 3> q_terminal{};  // terminal state weight Q_f, same units
  std::array<double, 2> r{};           // control weight (v, omega), s^2/m^2, s^2/rad^2
  std::array<double, 2> r_rate{};      // control-rate weight on u_k - u_{k-1}, same units
};

// One MPC problem: minimise over u = (v_0, omega_0, ..., v_{K-1}, omega_{K-1})
//   J(u) = sum_{k=0}^{K-1} (|x_k - r_k|_Q^2 + |u_k|_R^2 + |u_k - u_{k-1}|_Rrate^2) + |x_K - r_K|_Qf^2
// with x_0 = initial, x_{k+1} = f(x_k, u_k) (forward Euler, step dt), u_{-1} = previous_control,
// theta errors wrapped to [-pi, pi), subject to lower <= u <= upper.
struct MpcProblem {
  int horizon = 10;                 // K >= 1
  double dt = 0.1;                  // s, > 0
  MpcWeights weights;
  Pose2 initial;                    // x_0 (the robot frame origin in the tracker)
  std::vector<Pose2> reference;     // r_0..r_K: K + 1 poses in the frame of `initial`
  std::array<double, 2> previous_control{0.0, 0.0};  // u_{-1}: measured (v, omega)
  std::vector<double> lower;        // 2K lower bounds on u
  std::vector<double> upper;        // 2K upper bounds on u

  int variables() const { return 2 * horizon; }
  // True when the sizes are consistent (K >= 1, K + 1 reference poses, 2K bounds, dt > 0).
  bool is_consistent() const;
};

// States x_0..x_K (K + 1 poses) reached from problem.initial under controls `u` (size 2K).
// Headings are not wrapped (the cost wraps the errors).
std::vector<Pose2> rollout(const MpcProblem& problem, const double* u);

// J(u) for `u` of size 2K. When `gradient` is not null it receives dJ/du (2K values),
// computed analytically by the adjoint recursion in O(K).
double cost_and_gradient(const MpcProblem& problem, const double* u, double* gradient);

// The exact Hessian d^2J/du^2 (2K x 2K, row-major, symmetric, both triangles filled) at `u`,
// times `factor` (Ipopt's obj_factor). O(K^3). The wrapped heading error is treated as smooth
// (its derivative is 1 everywhere except at the wrap point itself).
std::vector<double> cost_hessian(const MpcProblem& problem, const double* u, double factor = 1.0);

}  // namespace saferpath::mpc
