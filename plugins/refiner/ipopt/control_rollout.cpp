#include "control_rollout.h"

#include <cmath>

namespace saferpath::refiner {

void ControlRollout::compute(const Pose2& start, const double* u, std::size_t horizon, double dt) {
  horizon_ = horizon;
  const std::size_t n = 2 * horizon;
  states_.assign(horizon + 1, start);
  jx_.assign((horizon + 1) * n, 0.0);
  jy_.assign((horizon + 1) * n, 0.0);
  jt_.assign((horizon + 1) * n, 0.0);
  for (std::size_t k = 0; k < horizon; ++k) {
    const Pose2& s = states_[k];
    const double v = u[2 * k], w = u[2 * k + 1];
    const double c = std::cos(s.theta), sn = std::sin(s.theta);
    states_[k + 1] = {s.x + v * c * dt, s.y + v * sn * dt, s.theta + w * dt};  // theta unwrapped on purpose
    const double* px = &jx_[k * n];
    const double* py = &jy_[k * n];
    const double* pt = &jt_[k * n];
    double* nx = &jx_[(k + 1) * n];
    double* ny = &jy_[(k + 1) * n];
    double* nt = &jt_[(k + 1) * n];
    for (std::size_t j = 0; j < n; ++j) {
      nx[j] = px[j] - v * sn * dt * pt[j];
      ny[j] = py[j] + v * c * dt * pt[j];
      nt[j] = pt[j];
    }
    nx[2 * k] += c * dt;
    ny[2 * k] += sn * dt;
    nt[2 * k + 1] += dt;
  }
}

}  // namespace saferpath::refiner
