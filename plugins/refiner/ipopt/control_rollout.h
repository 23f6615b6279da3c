#pragma once
// Single shooting of the unicycle over a control sequence, with the exact Jacobian of every
// state with respect to every control.
//
// Controls u = (v_0, w_0, ..., v_{K-1}, w_{K-1}); states x_0 (given) .. x_K with
//   x_{k+1} = x_k + v_k cos(th_k) dt,  y_{k+1} = y_k + v_k sin(th_k) dt,  th_{k+1} = th_k + w_k dt
// (the paper's kinematic model, forward Euler).

#include <vector>

#include "saferpath/geometry.h"

namespace saferpath::refiner {

class ControlRollout {
 public:
  // Rolls out `controls` (size 2K) from `start` with step `dt`.
  void compute(const Pose2& start, const double* controls, std::size_t horizon, double dt);

  std::size_t horizon() const { return horizon_; }
  std::size_t variables() const { return 2 * horizon_; }
  const Pose2& state(std::size_t k) const { return states_[k]; }
  // d state_k / d u, rows of length variables(): x, y and theta.
  const double* dx(std::size_t k) const { return &jx_[k * variables()]; }
  const double* dy(std::size_t k) const { return &jy_[k * variables()]; }
  const double* dtheta(std::size_t k) const { return &jt_[k * variables()]; }

 private:
  std::size_t horizon_ = 0;
  std::vector<Pose2> states_;
  std::vector<double> jx_, jy_, jt_;
};

}  // namespace saferpath::refiner
