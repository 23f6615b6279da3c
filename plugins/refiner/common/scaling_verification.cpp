#include "scaling_verification.h"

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
      const TubeCheck check = check_tube(candidate, field, s.tube.width, s.threshold, 0.02, 5, s.tube.first_pose);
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

}  // namespace saferpath::refiner
