#include "saferpath/solve_time_limit.h"

namespace saferpath {

void add_solve_time_parameter(ParameterSchema& schema, double default_seconds) {
  schema
      .add_double("max_solve_time", default_seconds,
                  "Wall-clock limit of one solver call (0 = none; when it binds, the answer depends on the machine's "
                  "speed and load; ignored where the run's TimeLimits are budgets only)")
      .unit("s")
      .at_least(0);
  schema.add_renamed("max_time", "max_solve_time");
  schema.add_renamed("max_cpu_time", "max_solve_time");
}

double solve_time_limit(const Parameters& parameters, TimeLimits time_limits) {
  return time_limits == TimeLimits::kEnforced ? parameters.get_double("max_solve_time") : 0.0;
}

}  // namespace saferpath
