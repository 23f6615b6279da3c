// `lateral_shift` refiner: the smallest sideways shift of the guidance that makes its whole
// tube safe.
//
// Candidate offsets 0, +step, -step, +2 step, ... up to max_shift (left first on ties) move
// every pose along its left normal; the shift ramps in linearly over the first `ramp_poses`
// poses so the trajectory still starts at the robot. A candidate is safe when, at every pose
// after the first and at `interpolation` points between poses, the centre and both tube edges
// (± robot width / 2) score <= threshold. The first safe candidate is returned; if none is,
// the result is infeasible and the guidance unchanged (the Refiner contract).
#include <cmath>
#include <vector>

#include "saferpath/plugin.h"
#include "saferpath/refiner.h"

namespace example {

using namespace saferpath;

class LateralShiftRefiner final : public Refiner {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_double("threshold", -0.05, "Safe when every tube point scores <= threshold (delta)").range(-1.0, 1.0);
    s.add_double("max_shift", 1.0, "Largest shift tried, either side").unit("m").greater_than(0);
    s.add_double("step", 0.05, "Spacing of the tried shifts").unit("m").greater_than(0);
    s.add_int("ramp_poses", 1, "Poses over which the shift ramps in from zero").at_least(1);
    s.add_int("interpolation", 3, "Extra checked points between consecutive poses").at_least(0).at_most(50);
    // A rule across parameters: `saferpath validate` checks it without constructing the plugin.
    s.add_check([](const Parameters& p) {
      if (p.get_double("step") > p.get_double("max_shift")) p.fail("step", "must not exceed max_shift");
    });
    return s;
  }

  LateralShiftRefiner(const Parameters& p, const PluginContext& context)
      : threshold_(p.get_double("threshold")),
        max_shift_(p.get_double("max_shift")),
        step_(p.get_double("step")),
        ramp_(static_cast<int>(p.get_int("ramp_poses"))),
        interpolation_(static_cast<int>(p.get_int("interpolation"))),
        half_width_(0.5 * context.robot->width) {}

  Refinement refine(const RefinementRequest& request) override {
    Refinement result;
    result.trajectory = request.guidance;
    const int steps = static_cast<int>(std::floor(max_shift_ / step_ + 1e-9));
    for (int k = 0; k <= 2 * steps; ++k) {
      // 0, +1, -1, +2, -2, ... steps (left is +y).
      const int magnitude = (k + 1) / 2;
      const double offset = magnitude == 0 ? 0.0 : step_ * magnitude * (k % 2 == 1 ? 1.0 : -1.0);
      const Trajectory candidate = shifted(request.guidance, offset);
      ++result.iterations;
      if (is_safe(candidate, request.field, result.evaluations)) {
        result.trajectory = candidate;
        result.feasible = true;
        result.cost = std::abs(offset);
        result.parameters = {offset};
        result.status = offset == 0.0 ? "unchanged" : "shifted";
        return result;
      }
    }
    result.status = "infeasible";
    result.message = "no shift within max_shift makes the tube safe";
    return result;
  }

 private:
  Trajectory shifted(const Trajectory& t, double offset) const {
    Trajectory out = t;
    for (std::size_t i = 0; i < out.poses.size(); ++i) {
      const double ramp = std::min(1.0, static_cast<double>(i) / ramp_);
      const double th = t.poses[i].theta;
      out.poses[i].x -= ramp * offset * std::sin(th);
      out.poses[i].y += ramp * offset * std::cos(th);
    }
    out.set_headings_from_geometry();
    return out;
  }

  bool is_safe(const Trajectory& t, const ScoreField& field, std::int64_t& evaluations) const {
    std::vector<Point2> points;
    for (std::size_t i = 0; i + 1 < t.poses.size(); ++i) {
      const Pose2& a = t.poses[i];
      const Pose2& b = t.poses[i + 1];
      for (int j = 1; j <= interpolation_ + 1; ++j) {  // the first pose is the robot itself: skipped
        const double s = static_cast<double>(j) / (interpolation_ + 1);
        const Point2 c{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)};
        const double th = std::atan2(b.y - a.y, b.x - a.x);
        const Point2 normal{-std::sin(th), std::cos(th)};
        points.push_back(c);
        points.push_back(c + half_width_ * normal);
        points.push_back(c - half_width_ * normal);
      }
    }
    std::vector<double> scores(points.size());
    field.score(points.data(), points.size(), scores.data());
    evaluations += static_cast<std::int64_t>(points.size());
    for (double s : scores)
      if (!(s <= threshold_)) return false;
    return true;
  }

  double threshold_, max_shift_, step_;
  int ramp_, interpolation_;
  double half_width_;
};

}  // namespace example

SAFERPATH_REGISTER_PLUGIN(example::LateralShiftRefiner, "lateral_shift",
                          "Example: smallest sideways shift of the guidance whose tube is safe")
