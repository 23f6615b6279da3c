#include "route_parameters.h"

namespace saferpath::route {

const BoundParameters<PlannerSettings>& planner_parameters() {
  using S = PlannerSettings;
  static const BoundParameters<S> bound = [] {
    BoundParameters<S> b;
    b.bind_enum<std::string>("planner", &S::planner, "rrtstar", {{"rrtstar", "rrtstar"}, {"rrtsharp", "rrtsharp"}},
                             "Asymptotically optimal OMPL planner: RRT* or RRT#");
    ParameterSchema& s = b.schema();
    s.add_double("clearance_margin", 0.05, "Required prior clearance beyond the footprint's circumscribed radius")
        .unit("m")
        .at_least(0);
    b.bind("validity_resolution", &S::resolution, 0.02, "Distance between clearance checks along a motion")
        .unit("m")
        .greater_than(0);
    b.bind("max_iterations", &S::max_iterations, std::int64_t{4000}, "Planner iterations (the deterministic budget)")
        .at_least(1);
    s.add_double("planning_time", 5.0,
                 "Wall-clock cap on planning and on simplification each (deterministic only when the iteration budget "
                 "ends first; ignored where the run's TimeLimits are budgets only)")
        .unit("s")
        .greater_than(0);
    b.bind("range", &S::range, 0.0, "Planner's maximum extension per step (0 = OMPL's default from the map size)")
        .unit("m")
        .at_least(0);
    b.bind("goal_bias", &S::goal_bias, 0.05, "Probability of sampling the goal").range(0, 1);
    b.bind("simplify", &S::simplify, true,
           "Shorten and smooth the route with OMPL's PathSimplifier (re-checked for clearance)");
    b.bind("interpolation_step", &S::interpolation_step, 0.05, "Spacing of the stored route's points")
        .unit("m")
        .greater_than(0);
    return b;
  }();
  return bound;
}

PlannerSettings planner_settings(const Parameters& p, const RobotDescription& robot, TimeLimits time_limits) {
  PlannerSettings s = planner_parameters().read(p);
  s.required_clearance = robot.footprint.circumscribed_radius() + p.get_double("clearance_margin");
  s.max_time = time_limits == TimeLimits::kEnforced ? p.get_double("planning_time") : 0.0;
  return s;
}

PlannerSettings planner_defaults() {
  return planner_settings(default_parameters(planner_parameters().schema()), RobotDescription{}, TimeLimits::kBudgetsOnly);
}

}  // namespace saferpath::route
