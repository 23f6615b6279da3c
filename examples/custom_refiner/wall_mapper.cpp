// `wall` mapper: an analytic score field — a straight wall parallel to the robot's heading —
// for trying refiners without a camera. Score = clamp(signed distance into the wall / scale).
#include <algorithm>
#include <memory>
#include <string>

#include "saferpath/plugin.h"
#include "saferpath/traversability_mapper.h"

namespace example {

using namespace saferpath;

class WallField final : public ScoreField {
 public:
  WallField(double side, double distance, double scale) : side_(side), distance_(distance), scale_(scale) {}
  void score(const Point2* points, std::size_t count, double* scores) const override {
    for (std::size_t i = 0; i < count; ++i) {
      const double into_wall = side_ * points[i].y - distance_;  // > 0 inside the wall
      scores[i] = is_finite(points[i]) ? std::clamp(into_wall / scale_, -1.0, 1.0) : 1.0;
    }
  }
  bool is_observed(Point2) const override { return true; }
  std::string describe() const override { return "wall at " + std::to_string(side_ * distance_) + " m"; }

 private:
  double side_, distance_, scale_;
};

class WallMapper final : public TraversabilityMapper {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_enum("side", "right", {"left", "right"}, "Which side of the robot the wall is on");
    s.add_double("distance", 0.2, "Lateral distance of the wall face from the robot's centre line").unit("m");
    s.add_double("scale", 0.5, "Distance over which the score goes from 0 to -1 (or +1)").unit("m").greater_than(0);
    return s;
  }
  WallMapper(const Parameters& p, const PluginContext&)
      : field_(std::make_shared<const WallField>(p.get_enum("side") == "left" ? 1.0 : -1.0, p.get_double("distance"),
                                                 p.get_double("scale"))) {}
  std::shared_ptr<const ScoreField> map(const Observation&) override { return field_; }

 private:
  std::shared_ptr<const ScoreField> field_;
};

}  // namespace example

SAFERPATH_REGISTER_PLUGIN(example::WallMapper, "wall", "Example: a straight wall beside the robot (analytic field)")
