#pragma once
// The mp_sves refiner's search parameters, declared once and bound to SvesSettings
// (saferpath/parameter_binding.h); the objective's are in objective_parameters.h.

#include "saferpath/parameter_binding.h"
#include "sves_optimizer.h"

namespace saferpath::refiner {

// particles ... verify_candidates, with the check min_variance < max_variance. The box bounds
// (lower, upper) come from the objective's scale_bounds: sves_settings() fills them.
const BoundParameters<SvesSettings>& sves_parameters();

// The search settings of a validated mp_sves block (its scale_bounds into lower and upper).
SvesSettings sves_settings(const Parameters& parameters);

// Every default, with the objective's default scale_bounds.
SvesSettings sves_defaults();

}  // namespace saferpath::refiner
