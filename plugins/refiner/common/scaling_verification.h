#pragma once
// The independent check that every scaling refiner applies before it reports `feasible`: the
// candidates W = diag(w_x, w_y), best first, on the dense tube (check_tube: stations every
// 2 cm, 5 points across, against δ, from the objective's first pose); the first that passes is
// the answer.

#include <array>
#include <cstdint>
#include <vector>

#include "saferpath/refinement.h"
#include "saferpath/score_field.h"
#include "saferpath/trajectory.h"
#include "scaling_objective.h"

namespace saferpath::refiner {

// A candidate scaling and its cost J.
struct ScalingChoice {
  double w_x = 1.0, w_y = 1.0;
  double cost = 0.0;
};

// The first candidate that passed, if any, and what checking cost.
struct VerifiedScaling {
  bool found = false;
  ScalingChoice choice;
  Trajectory trajectory;           // the scaled guidance of `choice` (when found)
  std::int64_t checked_points = 0; // tube points the checks looked up
  int rejected = 0;                // candidates that failed the check before it
};

// Checks `candidates` in order on `field` with the objective's tube width, threshold δ and first
// pose; with verify = false the first candidate is taken unchecked.
VerifiedScaling first_verified(const ScalingObjective& objective, const std::vector<ScalingChoice>& candidates,
                               const ScoreField& field, bool verify = true);

// The answer of a search that found no safe scaling (refinement.h): the guidance itself, W = I
// as its parameters and the objective's cost of W = I (one evaluation of `objective`), so the
// three fields describe one trajectory. `best_seen`, the search's best sample, is named in
// `message` (appended). Sets trajectory, parameters, cost and feasible = false.
void answer_with_the_guidance(Refinement& out, ScalingObjective& objective, const Trajectory& guidance,
                              const ScalingChoice* best_seen);

}  // namespace saferpath::refiner
