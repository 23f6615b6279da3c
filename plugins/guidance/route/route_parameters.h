#pragma once
// The route guidance's planner parameters, declared once and bound to PlannerSettings
// (saferpath/parameter_binding.h). The follower's and imperfections' keys are the plugin's own.

#include "route_planner.h"
#include "saferpath/parameter_binding.h"
#include "saferpath/plugin_context.h"
#include "saferpath/robot_description.h"

namespace saferpath::route {

// planner, clearance_margin, validity_resolution, max_iterations, planning_time, range,
// goal_bias, simplify, interpolation_step.
const BoundParameters<PlannerSettings>& planner_parameters();

// The planner settings of a validated route block: required_clearance = the footprint's
// circumscribed radius + clearance_margin; max_time = planning_time under TimeLimits::kEnforced,
// 0 (none) under kBudgetsOnly.
PlannerSettings planner_settings(const Parameters& parameters, const RobotDescription& robot, TimeLimits time_limits);

// Every default (RobotDescription{}'s footprint, budgets only: no wall-clock cap).
PlannerSettings planner_defaults();

}  // namespace saferpath::route
