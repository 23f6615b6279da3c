#include "scaling_verification.h"

#include <cmath>
#include <sstream>

#include <utility>

#include "saferpath/tube.h"

namespace saferpath::refiner {

VerifiedScaling first_verified(const ScalingObjective& objective, const std::vector<ScalingChoice>& candidates,
                               const ScoreField& field, bool verify) {
  const ScalingObjectiveSettings& s = objective.settings();
  VerifiedScaling out;
  for (const ScalingChoice& c : candidates) {
    Trajectory candidate = objective.trajectory(c.w_x, c.w_y);
    if (verify) {
      const TubeCheck check = verify_feasibility(candidate, field, FeasibilityCheck{s.threshold, s.tube.width, s.tube.first_pose});
      out.checked_points += static_cast<std::int64_t>(check.points);
      if (!check.safe) {
        ++out.rejected;
        continue;
      }
    }
    out.found = true;
    out.choice = c;
    out.trajectory = std::move(candidate);
    return out;
  }
  return out;
}

void answer_with_the_guidance(Refinement& out, ScalingObjective& objective, const Trajectory& guidance,
                              const ScalingChoice* best_seen) {
  out.trajectory = guidance;
  out.feasible = false;
  out.parameters = {1.0, 1.0};
  const double cost = objective.evaluate(1.0, 1.0).cost;
  out.cost = std::isfinite(cost) ? cost : 0.0;
  if (best_seen != nullptr) {
    std::ostringstream m;
    m << "best sample w = (" << best_seen->w_x << ", " << best_seen->w_y << "), cost " << best_seen->cost;
    out.message += (out.message.empty() ? "" : "; ") + m.str();
  }
}

}  // namespace saferpath::refiner
