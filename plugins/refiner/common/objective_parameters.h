#pragma once
// The configuration of the scaling objective, shared by the refiners that use it.

#include "saferpath/parameters.h"
#include "saferpath/robot_description.h"
#include "scaling_objective.h"

namespace saferpath::refiner {

// Adds the objective's parameters (weights, threshold δ, tube sampling) to `schema`, with the
// official SaferPath constants as defaults, and the check of `scale_bounds` (each minimum below
// its maximum, W = I inside) that every refiner of the objective shares.
void add_scaling_objective_parameters(ParameterSchema& schema);

// Reads them back; the tube width defaults to the robot width plus 2 tube_margin (tube_width: 0).
ScalingObjectiveSettings scaling_objective_settings(const Parameters& parameters, const RobotDescription& robot);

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
