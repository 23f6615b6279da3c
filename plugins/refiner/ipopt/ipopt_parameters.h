#pragma once
// The ipopt refiner's parameters, declared once and bound to SafetyNlpSettings
// (saferpath/parameter_binding.h), with the solver's own keys beside them.

#include "saferpath/parameter_binding.h"
#include "saferpath/robot_description.h"
#include "safety_nlp.h"

namespace saferpath::refiner {

// The safety terms (objective_parameters.h), control_weight and verify_candidates bound; the
// solver (max_iterations, max_solve_time, tolerance), start and warm_start, the forward reach,
// field smoothing and tube keys declared.
const BoundParameters<SafetyNlpSettings>& ipopt_parameters();

// The NLP settings of a validated ipopt block on `robot` (its width for the tube, its speed
// limits for the controls); min_forward is left 0 (the refiner sets it per frame).
SafetyNlpSettings safety_nlp_settings(const Parameters& parameters, const RobotDescription& robot);

// Every default, on `robot`.
SafetyNlpSettings ipopt_defaults(const RobotDescription& robot = RobotDescription{});

}  // namespace saferpath::refiner
