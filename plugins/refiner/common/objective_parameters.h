#pragma once
// The parameters of the refiners' safety problem, declared once and bound to the fields of
// their settings (saferpath/parameter_binding.h): the safety terms every refiner shares
// (threshold δ, search margin, tracking and safety weights), the scaling objective's, the tube
// sampling, the forward reach and the field smoothing. The schema holds the only defaults.

#include <string>

#include "saferpath/parameter_binding.h"
#include "saferpath/parameters.h"
#include "saferpath/robot_description.h"
#include "scaling_objective.h"

namespace saferpath::refiner {

// Declares threshold, search_margin, tracking_weights and safety_weight and binds them to the
// fields of the same names (tracking_weights to q_x, q_y, q_theta) of any settings type that
// has them (ScalingObjectiveSettings, the ipopt refiner's SafetyNlpSettings).
template <class Settings>
void bind_safety_terms(BoundParameters<Settings>& b, const std::string& search) {
  b.bind("threshold", &Settings::threshold, -0.08,
         "Safety threshold delta: feasible when every point of the dense tube scores <= delta")
      .range(-1.0, 1.0);
  b.bind("search_margin", &Settings::search_margin, 0.02,
         "The " + search + " demands every tube point <= delta - margin, so that its answers (on the sparser "
         "search tube) survive the dense independent check against delta (official: 0)")
      .range(0.0, 1.0);
  b.schema().add_doubles("tracking_weights", {100.0, 100.0, 50.0}, "Q = diag(q_x, q_y, q_theta) of the tracking term")
      .length(3, 3)
      .at_least(0);
  b.derive([](const Parameters& p, Settings& s) {
    const std::vector<double>& q = p.get_doubles("tracking_weights");
    s.q_x = q[0];
    s.q_y = q[1];
    s.q_theta = q[2];
  });
  b.bind("safety_weight", &Settings::safety_weight, 50.0, "lambda_s: weight of the summed tube scores").at_least(0);
}

// The scaling objective's parameters (safety terms, the other weights, scale_bounds with its
// check that each minimum is below its maximum and W = I inside, the forward reach and the
// tube), bound to ScalingObjectiveSettings except for what needs the robot (the tube width,
// the forward reach): scaling_objective_settings() fills those.
const BoundParameters<ScalingObjectiveSettings>& scaling_objective_parameters();

// The settings of a block validated against a schema that appended
// scaling_objective_parameters().schema(); the tube width defaults to the robot width plus
// 2 tube_margin (tube_width: 0).
ScalingObjectiveSettings scaling_objective_settings(const Parameters& parameters, const RobotDescription& robot);

// The objective's settings with every default (the robot: RobotDescription{}'s width unless given).
ScalingObjectiveSettings scaling_objective_defaults(const RobotDescription& robot = RobotDescription{});

// Adds field_smoothing (m; 0 = none), for the gradient-based refiners (smoothed_score_field.h).
void add_field_smoothing_parameter(ParameterSchema& schema);

// Adds min_forward_length and min_forward_from (part of the objective's parameters; alone for
// refiners with another objective).
void add_forward_reach_parameters(ParameterSchema& schema);

// The forward reach a feasible refinement needs (min_forward_length, measured from the robot or
// beyond the camera's blind zone as min_forward_from says); 0 = none.
double minimum_forward_length(const Parameters& parameters, const RobotDescription& robot);

// Adds the tube-sampling parameters alone (tube_width, tube_lateral_points,
// tube_interpolation, tube_first_pose, tube_margin) — for refiners with another objective.
void add_tube_parameters(ParameterSchema& schema);
TubeSpec tube_spec(const Parameters& parameters, const RobotDescription& robot);

}  // namespace saferpath::refiner
