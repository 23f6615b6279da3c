#include "action_decoding.h"

#include <cmath>

namespace saferpath::models {

std::vector<Pose2> decode_gnm_vint(const float* action, std::size_t steps, HeadingSource heading) {
  std::vector<Pose2> poses{{0.0, 0.0, 0.0}};
  double x = 0.0, y = 0.0;
  for (std::size_t k = 0; k < steps; ++k) {
    const float* row = action + 4 * k;
    x += static_cast<double>(row[0]);
    y += static_cast<double>(row[1]);
    double theta = 0.0;
    const double c = row[2], s = row[3];
    if (c != 0.0 || s != 0.0) theta = std::atan2(s, c);  // the angle of (c, s) / |(c, s)|
    poses.push_back({x, y, theta});
  }
  if (heading == HeadingSource::kGeometry) set_headings_from_geometry(poses);
  return poses;
}

std::vector<Pose2> decode_nomad(const float* naction, std::size_t steps, const ActionStats& stats) {
  std::vector<Pose2> poses{{0.0, 0.0, 0.0}};
  double x = 0.0, y = 0.0;
  for (std::size_t k = 0; k < steps; ++k) {
    const double nx = naction[2 * k], ny = naction[2 * k + 1];
    x += (nx + 1.0) / 2.0 * (stats.max[0] - stats.min[0]) + stats.min[0];
    y += (ny + 1.0) / 2.0 * (stats.max[1] - stats.min[1]) + stats.min[1];
    poses.push_back({x, y, 0.0});
  }
  set_headings_from_geometry(poses);
  return poses;
}

Trajectory to_metric(const std::vector<Pose2>& model_units, double scale, double dt) {
  Trajectory t;
  t.frame = Frame::kRobot;
  t.dt = dt;
  t.poses.reserve(model_units.size());
  for (const Pose2& p : model_units) t.poses.push_back({scale * p.x, scale * p.y, p.theta});
  return t;
}

}  // namespace saferpath::models
