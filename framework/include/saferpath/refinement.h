#pragma once
// Result of a refiner: the trajectory to execute and how it was obtained.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "saferpath/trajectory.h"
#include "saferpath/tube.h"

namespace saferpath {

// What a refiner returns for one guidance trajectory.
// When `feasible` is false, `trajectory` is the guidance itself and `parameters` and `cost`
// describe it too: the scaling refiners (mp_sves, nlopt, scaling_nlp) give W = I = [1, 1] and
// the objective's cost of it, and name the best sample their search saw in `message`; a refiner
// whose decision variables cannot express the guidance (ipopt's controls) leaves `parameters`
// empty and `cost` 0.
struct Refinement {
  Trajectory trajectory;          // robot frame at capture (same frame as the guidance)
  bool feasible = false;          // every safety constraint holds along `trajectory`
  double cost = 0.0;              // objective value of `trajectory` (refiner-specific units)
  std::vector<double> parameters; // decision variables of the result (e.g. w_x, w_y)
  int iterations = 0;             // solver iterations run
  std::int64_t evaluations = 0;   // objective evaluations (score look-ups for samplers)
  std::string status;             // short machine-readable status ("converged", "infeasible")
  std::string message;            // human-readable detail
  // Set, with feasible = true, when `feasible` is a search's own claim on its sparser constraint
  // points, not verify_feasibility() of `trajectory` (mp_sves with verify: false): what the
  // claim is against. Unset otherwise. The emergency indicator verifies such a claim itself.
  std::optional<FeasibilityCheck> unchecked_claim;

  // One line, e.g. "feasible cost=1.23 iterations=10 evaluations=3700 params=[0.91, 1.2]".
  std::string brief_report() const;
};

}  // namespace saferpath
