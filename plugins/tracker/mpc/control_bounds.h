#pragma once
// Box bounds on the MPC controls from the velocity limits and, optionally, the acceleration
// limits applied to the measured velocity.

#include <vector>

#include "mpc_settings.h"

namespace saferpath::mpc {

// Fills `lower`/`upper` (resized to 2K) with the bounds of u = (v_0, omega_0, ...):
//   v_k in [min_v, max_v], omega_k in [-max_omega, max_omega], and, with acceleration_bounds,
//   additionally within (k+1) dt a_max of the measured (v, omega) — exact for the first control,
//   a necessary (not sufficient) condition for the later ones.
// When the measured velocity is so far outside the limits that the intersection is empty, both
// bounds are set to the nearest velocity limit (velocity limits win over acceleration limits).
void control_bounds(const MpcSettings& settings, double measured_v, double measured_omega, std::vector<double>& lower,
                    std::vector<double>& upper);

}  // namespace saferpath::mpc
