#pragma once
// The one time-limit parameter of every solver plugin: `max_solve_time`.

#include "saferpath/parameters.h"
#include "saferpath/plugin_context.h"

namespace saferpath {

// Adds `max_solve_time` (s, >= 0, 0 = no limit): the wall-clock time one solver call may take
// (a refiner with several starting points gives each start this much; waiting for the
// process-wide Ipopt lock does not count). Where it binds, the answer depends on the machine's
// speed and load; runs whose TimeLimits are budgets only ignore it (solve_time_limit()). Also
// declares the names it replaced (`max_time`, `max_cpu_time`) as renamed.
void add_solve_time_parameter(ParameterSchema& schema, double default_seconds);

// The limit a plugin applies: `max_solve_time` under TimeLimits::kEnforced, 0 (none) under
// kBudgetsOnly.
double solve_time_limit(const Parameters& parameters, TimeLimits time_limits);

}  // namespace saferpath
