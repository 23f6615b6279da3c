#include "control_bounds.h"

#include <algorithm>

namespace saferpath::mpc {
namespace {

void one_bound(double lo_limit, double hi_limit, double measured, double reach, bool use_reach, double& lo,
               double& hi) {
  lo = lo_limit;
  hi = hi_limit;
  if (!use_reach) return;
  lo = std::max(lo, measured - reach);
  hi = std::min(hi, measured + reach);
  if (lo > hi) lo = hi = measured > hi_limit ? hi_limit : lo_limit;
}

}  // namespace

void control_bounds(const MpcSettings& s, double measured_v, double measured_omega, std::vector<double>& lower,
                    std::vector<double>& upper) {
  const auto n = static_cast<std::size_t>(2 * s.horizon);
  lower.resize(n);
  upper.resize(n);
  for (int k = 0; k < s.horizon; ++k) {
    const double steps = (k + 1) * s.dt;
    one_bound(s.min_v, s.max_v, measured_v, s.max_linear_acceleration * steps, s.acceleration_bounds, lower[2 * k],
              upper[2 * k]);
    one_bound(-s.max_omega, s.max_omega, measured_omega, s.max_angular_acceleration * steps, s.acceleration_bounds,
              lower[2 * k + 1], upper[2 * k + 1]);
  }
}

}  // namespace saferpath::mpc
