#include <gtest/gtest.h>

#include <cmath>

#include "saferpath/unicycle.h"

namespace saferpath {
namespace {

RobotDescription robot() {
  RobotDescription r;
  r.max_linear_velocity = 1.0;
  r.max_angular_velocity = 2.0;
  r.max_linear_acceleration = 0.5;
  r.max_angular_acceleration = 1.0;
  return r;
}

TEST(Unicycle, FullCircleReturnsToStart) {
  // v = 1, omega = 1: a circle of radius 1 in 2*pi seconds.
  const Pose2 start{1.0, -2.0, 0.3};
  Pose2 p = start;
  for (int i = 0; i < 100; ++i) p = integrate_unicycle(p, 1.0, 1.0, 2 * M_PI / 100);
  EXPECT_NEAR(p.x, start.x, 1e-9);
  EXPECT_NEAR(p.y, start.y, 1e-9);
  EXPECT_NEAR(wrap_angle(p.theta - start.theta), 0.0, 1e-9);
  // Half circle from the origin facing +x ends at (0, 2r) facing -x.
  const Pose2 half = integrate_unicycle({0, 0, 0}, 0.5, 0.5, M_PI / 0.5);
  EXPECT_NEAR(half.x, 0.0, 1e-9);
  EXPECT_NEAR(half.y, 2.0, 1e-9);
}

TEST(Unicycle, StraightLineWithVanishingOmega) {
  const Pose2 p = integrate_unicycle({0, 0, M_PI / 2}, 2.0, 0.0, 1.5);
  EXPECT_NEAR(p.x, 0.0, 1e-12);
  EXPECT_NEAR(p.y, 3.0, 1e-12);
}

TEST(Unicycle, AccelerationAndVelocityLimits) {
  RobotState s;
  const RobotDescription r = robot();
  const Command c = limit_command(s, {5.0, -5.0}, r, 0.1);
  EXPECT_NEAR(c.v, 0.05, 1e-12);       // 0.5 m/s^2 * 0.1 s
  EXPECT_NEAR(c.omega, -0.1, 1e-12);   // 1 rad/s^2 * 0.1 s
  for (int i = 0; i < 100; ++i) s = step_unicycle(s, {5.0, -5.0}, r, 0.1);
  EXPECT_NEAR(s.v, 1.0, 1e-12);
  EXPECT_NEAR(s.omega, -2.0, 1e-12);
  EXPECT_NEAR(s.time, 10.0, 1e-9);
}

}  // namespace
}  // namespace saferpath
