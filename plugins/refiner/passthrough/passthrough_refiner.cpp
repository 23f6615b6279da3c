// `passthrough` refiner: returns the guidance unchanged and reports whether it is safe.
#include <algorithm>
#include <vector>

#include "saferpath/plugin.h"
#include "saferpath/refiner.h"

namespace saferpath {
namespace {

class PassthroughRefiner final : public Refiner {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_double("threshold", 0.0, "Feasible when every waypoint scores <= threshold (delta)").range(-1.0, 1.0);
    return s;
  }
  PassthroughRefiner(const Parameters& p, const PluginContext&) : threshold_(p.get_double("threshold")) {}

  Refinement refine(const RefinementRequest& request) override {
    const Trajectory& guidance = request.guidance;
    std::vector<Point2> points;
    points.reserve(guidance.size());
    for (const Pose2& pose : guidance.poses) points.push_back(pose.position());
    std::vector<double> scores(points.size());
    request.field.score(points.data(), points.size(), scores.data());

    Refinement r;
    r.trajectory = guidance;
    r.cost = scores.empty() ? 0.0 : *std::max_element(scores.begin(), scores.end());
    r.feasible = r.cost <= threshold_;
    r.evaluations = static_cast<std::int64_t>(points.size());
    r.status = r.feasible ? "unchanged" : "infeasible";
    r.message = "largest waypoint score " + std::to_string(r.cost);
    return r;
  }

 private:
  double threshold_;
};

}  // namespace
}  // namespace saferpath

SAFERPATH_REGISTER_PLUGIN(saferpath::PassthroughRefiner, "passthrough",
                          "Keeps the guidance as is; feasible when every waypoint scores <= threshold")
