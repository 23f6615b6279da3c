#include "saferpath/tube.h"

#include <algorithm>
#include <cmath>

namespace saferpath {
namespace {

void add_station(Point2 centre, double heading, const TubeSpec& spec, std::size_t station, std::vector<Point2>& out,
                 std::vector<std::size_t>* station_of) {
  const Point2 normal{-std::sin(heading), std::cos(heading)};
  const int n = std::max(1, spec.lateral_points);
  for (int j = 0; j < n; ++j) {
    const double alpha = n == 1 ? 0.0 : spec.width * (static_cast<double>(j) / (n - 1) - 0.5);
    out.push_back(centre + alpha * normal);
    if (station_of) station_of->push_back(station);
  }
}

}  // namespace

std::size_t tube_point_count(std::size_t pose_count, const TubeSpec& spec) {
  if (pose_count == 0) return 0;
  const std::size_t lateral = static_cast<std::size_t>(std::max(1, spec.lateral_points));
  const std::size_t interp = static_cast<std::size_t>(std::max(0, spec.interpolation));
  std::size_t stations = 0;
  for (std::size_t k = 0; k < pose_count; ++k) {
    if (k >= spec.first_pose) stations += 1;
    if (k + 1 < pose_count && k + 1 >= spec.first_pose) stations += interp;
  }
  return stations * lateral;
}

void append_tube_points(const std::vector<Pose2>& poses, const TubeSpec& spec, std::vector<Point2>& out,
                        std::vector<std::size_t>* station_of) {
  const int interp = std::max(0, spec.interpolation);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    if (k >= spec.first_pose) add_station(poses[k].position(), poses[k].theta, spec, k, out, station_of);
    if (k + 1 >= poses.size() || k + 1 < spec.first_pose || interp == 0) continue;
    const Pose2& a = poses[k];
    const Pose2& b = poses[k + 1];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double heading = std::hypot(dx, dy) > 1e-12 ? std::atan2(dy, dx) : a.theta;
    for (int j = 1; j <= interp; ++j) {
      const double s = static_cast<double>(j) / (interp + 1);
      add_station({a.x + s * dx, a.y + s * dy}, heading, spec, k + 1, out, station_of);
    }
  }
}

TubeCheck check_tube(const Trajectory& trajectory, const ScoreField& field, double width, double threshold,
                     double spacing, int lateral_points, std::size_t first_pose) {
  TubeCheck result;
  const std::vector<Pose2>& p = trajectory.poses;
  if (p.size() <= first_pose || !(spacing > 0)) return result;
  TubeSpec spec;
  spec.width = width;
  spec.lateral_points = lateral_points;
  spec.interpolation = 0;
  spec.first_pose = 0;
  std::vector<Pose2> stations;
  // From the pose before first_pose (exclusive) along every segment, every `spacing` metres.
  const std::size_t start = first_pose == 0 ? 0 : first_pose - 1;
  if (first_pose == 0) stations.push_back(p[0]);
  for (std::size_t k = start; k + 1 < p.size(); ++k) {
    const double dx = p[k + 1].x - p[k].x, dy = p[k + 1].y - p[k].y;
    const double length = std::hypot(dx, dy);
    const double heading = length > 1e-12 ? std::atan2(dy, dx) : p[k + 1].theta;
    const int n = std::max(1, static_cast<int>(std::ceil(length / spacing)));
    for (int j = 1; j <= n; ++j) {
      const double s = static_cast<double>(j) / n;
      stations.push_back({p[k].x + s * dx, p[k].y + s * dy, heading});
    }
  }
  std::vector<Point2> points;
  append_tube_points(stations, spec, points);
  std::vector<double> scores(points.size());
  field.score(points.data(), points.size(), scores.data());
  result.points = points.size();
  result.max_score = scores.empty() ? 0.0 : -1.0;
  for (double s : scores) {
    const double v = std::isnan(s) ? 1.0 : s;
    result.max_score = std::max(result.max_score, v);
    if (!(v <= threshold)) ++result.violations;
  }
  result.safe = result.points > 0 && result.violations == 0;
  return result;
}

TubeCheck verify_feasibility(const Trajectory& trajectory, const ScoreField& field, const FeasibilityCheck& check) {
  return check_tube(trajectory, field, check.width, check.threshold, 0.02, 5, check.first_pose);
}

std::vector<int> rank_by_safety(const std::vector<Trajectory>& candidates, const ScoreField& field, double width,
                                double threshold) {
  struct Ranked {
    int index;
    TubeCheck check;
  };
  std::vector<Ranked> ranked;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Trajectory& c = candidates[i];
    if (c.empty() || !c.is_finite()) continue;
    ranked.push_back({static_cast<int>(i), check_tube(c, field, width, threshold)});
  }
  // check_tube() reads a NaN score as 1, so every max_score is a number and the order is strict.
  std::sort(ranked.begin(), ranked.end(), [](const Ranked& a, const Ranked& b) {
    if (a.check.max_score != b.check.max_score) return a.check.max_score < b.check.max_score;
    if (a.check.violations != b.check.violations) return a.check.violations < b.check.violations;
    return a.index < b.index;
  });
  std::vector<int> order;
  order.reserve(ranked.size());
  for (const Ranked& r : ranked) order.push_back(r.index);
  return order;
}

int safest_trajectory(const std::vector<Trajectory>& candidates, const ScoreField& field, double width,
                      double threshold) {
  const std::vector<int> order = rank_by_safety(candidates, field, width, threshold);
  return order.empty() ? -1 : order.front();
}

}  // namespace saferpath
