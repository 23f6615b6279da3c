#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "saferpath/geometry.h"
#include "saferpath/trajectory.h"

namespace saferpath {
namespace {

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  EXPECT_NEAR(wrap_angle(3 * M_PI), -M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * M_PI), -M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle(M_PI / 2 + 4 * M_PI), M_PI / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-M_PI / 2 - 6 * M_PI), -M_PI / 2, 1e-12);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> any(-100, 100);
  for (int i = 0; i < 1000; ++i) {
    const double a = any(rng);
    const double w = wrap_angle(a);
    EXPECT_GE(w, -M_PI);
    EXPECT_LT(w, M_PI);
    EXPECT_NEAR(std::remainder(a - w, 2 * M_PI), 0.0, 1e-9);
  }
  EXPECT_TRUE(std::isnan(wrap_angle(std::nan(""))));
}

TEST(Pose2, ComposeMatchesHandComputedTransform) {
  const Pose2 parent{1.0, 2.0, M_PI / 2};
  const Pose2 child{1.0, 0.0, 0.0};
  const Pose2 out = parent.compose(child);
  // Forward of a robot facing +y is +y.
  EXPECT_NEAR(out.x, 1.0, 1e-12);
  EXPECT_NEAR(out.y, 3.0, 1e-12);
  EXPECT_NEAR(out.theta, M_PI / 2, 1e-12);
}

TEST(Pose2, InverseAndTransformsRoundTrip) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-10, 10), ang(-M_PI, M_PI);
  for (int i = 0; i < 200; ++i) {
    const Pose2 a{pos(rng), pos(rng), ang(rng)};
    const Pose2 id = a.inverse().compose(a);
    EXPECT_NEAR(id.x, 0, 1e-9);
    EXPECT_NEAR(id.y, 0, 1e-9);
    EXPECT_NEAR(id.theta, 0, 1e-9);
    const Point2 p{pos(rng), pos(rng)};
    const Point2 back = a.inverse_transform(a.transform(p));
    EXPECT_NEAR(back.x, p.x, 1e-9);
    EXPECT_NEAR(back.y, p.y, 1e-9);
    const Point2 via_pose = a.compose({p.x, p.y, 0}).position();
    EXPECT_NEAR(via_pose.x, a.transform(p).x, 1e-9);
    EXPECT_NEAR(via_pose.y, a.transform(p).y, 1e-9);
  }
}

TEST(Trajectory, RobotOdomConversionsRoundTrip) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> pos(-5, 5), ang(-M_PI, M_PI);
  Trajectory t;
  t.frame = Frame::kRobot;
  t.capture_pose = {pos(rng), pos(rng), ang(rng)};
  for (int i = 0; i < 8; ++i) t.poses.push_back({0.25 * i, 0.1 * i * i, ang(rng)});
  const Trajectory odom = t.to_odom();
  EXPECT_EQ(odom.frame, Frame::kOdom);
  const Trajectory back = odom.to_robot(t.capture_pose);
  ASSERT_EQ(back.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(back.poses[i].x, t.poses[i].x, 1e-9);
    EXPECT_NEAR(back.poses[i].y, t.poses[i].y, 1e-9);
    EXPECT_NEAR(wrap_angle(back.poses[i].theta - t.poses[i].theta), 0.0, 1e-9);
  }
  // Expressed at another pose and back to odom: the odom positions do not change.
  const Pose2 elsewhere{pos(rng), pos(rng), ang(rng)};
  const Trajectory again = odom.to_robot(elsewhere).to_odom();
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(again.poses[i].x, odom.poses[i].x, 1e-9);
    EXPECT_NEAR(again.poses[i].y, odom.poses[i].y, 1e-9);
  }
}

TEST(Trajectory, KnownOdomConversion) {
  Trajectory t = Trajectory::from_points({{0, 0}, {1, 0}}, 0.5, Frame::kRobot, {2.0, 1.0, M_PI / 2});
  const Trajectory odom = t.to_odom();
  EXPECT_NEAR(odom.poses[1].x, 2.0, 1e-12);
  EXPECT_NEAR(odom.poses[1].y, 2.0, 1e-12);
  EXPECT_NEAR(odom.poses[1].theta, M_PI / 2, 1e-12);
}

TEST(Trajectory, HeadingsFollowGeometry) {
  Trajectory t = Trajectory::from_points({{0, 0}, {0, 0}, {1, 1}, {1, 2}, {1, 2}}, 0.1, Frame::kRobot);
  EXPECT_NEAR(t.poses[0].theta, M_PI / 4, 1e-12);  // leading zero-length segment takes the first direction
  EXPECT_NEAR(t.poses[1].theta, M_PI / 4, 1e-12);
  EXPECT_NEAR(t.poses[2].theta, M_PI / 2, 1e-12);
  EXPECT_NEAR(t.poses[3].theta, M_PI / 2, 1e-12);  // zero-length segment keeps the heading before it
  EXPECT_NEAR(t.poses[4].theta, M_PI / 2, 1e-12);
  EXPECT_NEAR(t.length(), std::sqrt(2.0) + 1.0, 1e-12);
}

TEST(Trajectory, FinitenessCheck) {
  Trajectory t = Trajectory::from_points({{0, 0}, {1, 0}}, 0.1, Frame::kRobot);
  EXPECT_TRUE(t.is_finite());
  t.poses[1].y = std::nan("");
  EXPECT_FALSE(t.is_finite());
  t.poses[1].y = 0;
  t.dt = 0;
  EXPECT_FALSE(t.is_finite());
}

}  // namespace
}  // namespace saferpath
