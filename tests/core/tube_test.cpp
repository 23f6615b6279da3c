#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "saferpath/tube.h"

namespace saferpath {
namespace {

// Obstacle where y > edge (left of the line): score = clamp((y - edge) / 0.1, -1, 1).
class LeftWall : public ScoreField {
 public:
  explicit LeftWall(double edge) : edge_(edge) {}
  void score(const Point2* p, std::size_t n, double* s) const override {
    for (std::size_t i = 0; i < n; ++i) s[i] = std::clamp((p[i].y - edge_) / 0.1, -1.0, 1.0);
  }
  bool is_observed(Point2) const override { return true; }
  std::string describe() const override { return "left wall"; }

 private:
  double edge_;
};

TEST(Tube, StraightTrajectoryPointsAreKnown) {
  const Trajectory t = Trajectory::from_points({{0, 0}, {1, 0}, {2, 0}}, 0.5, Frame::kRobot);
  TubeSpec spec;
  spec.width = 0.4;
  spec.lateral_points = 3;
  spec.interpolation = 1;
  spec.first_pose = 1;
  std::vector<Point2> points;
  std::vector<std::size_t> station;
  append_tube_points(t.poses, spec, points, &station);
  // Stations: mid of segment 0-1 (x=0.5), pose 1 (x=1), mid of 1-2 (x=1.5), pose 2 (x=2).
  ASSERT_EQ(points.size(), 12u);
  EXPECT_EQ(points.size(), tube_point_count(t.size(), spec));
  const double xs[] = {0.5, 1.0, 1.5, 2.0};
  for (int s = 0; s < 4; ++s) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(points[3 * s + j].x, xs[s], 1e-12);
      EXPECT_NEAR(points[3 * s + j].y, -0.2 + 0.2 * j, 1e-12);
    }
  }
  EXPECT_EQ(station[0], 1u);
  EXPECT_EQ(station[11], 2u);
  spec.first_pose = 0;
  spec.lateral_points = 1;
  spec.interpolation = 0;
  points.clear();
  append_tube_points(t.poses, spec, points);
  EXPECT_EQ(points.size(), 3u);
}

TEST(Tube, NormalFollowsTheHeading) {
  const Trajectory t = Trajectory::from_points({{0, 0}, {0, 1}}, 0.5, Frame::kRobot);  // heading +y
  TubeSpec spec;
  spec.width = 0.2;
  spec.lateral_points = 2;
  spec.interpolation = 0;
  std::vector<Point2> points;
  append_tube_points(t.poses, spec, points);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_NEAR(points[0].x, 0.1, 1e-12);  // right of a robot heading +y is +x
  EXPECT_NEAR(points[1].x, -0.1, 1e-12);
}

TEST(Tube, IndependentCheckFindsThinViolations) {
  const Trajectory t = Trajectory::from_points({{0, 0}, {1, 0}, {2, 0}}, 0.5, Frame::kRobot);
  // Wall edge at y = 0.2: the left tube edge (y = 0.15) scores -0.5.
  TubeCheck c = check_tube(t, LeftWall(0.2), 0.3, -0.4);
  EXPECT_TRUE(c.safe);
  EXPECT_NEAR(c.max_score, -0.5, 1e-12);
  EXPECT_EQ(c.violations, 0u);
  c = check_tube(t, LeftWall(0.2), 0.3, -0.6);
  EXPECT_FALSE(c.safe);
  EXPECT_GT(c.violations, 0u);
  // Stations every 2 cm from pose 0 (exclusive) to pose 2, 5 across: 100 x 5 points.
  EXPECT_EQ(c.points, 500u);
  // A trajectory with nothing after the skipped first pose has nothing to check: not "safe".
  EXPECT_FALSE(check_tube(Trajectory::from_points({{0, 0}}, 0.5, Frame::kRobot), LeftWall(1), 0.3, 0).safe);
}

}  // namespace
}  // namespace saferpath
