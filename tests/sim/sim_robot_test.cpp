// The simulated robot: limits, no penetration, one collision event per contact episode.
#include "saferpath/sim/sim_robot.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sim_test_helpers.h"

namespace saferpath::sim {
namespace {

using testing::circle_robot;
using testing::rectangle_robot;

// A wall whose near face is the line x = 2.
World wall_world(double thickness = 0.1) {
  return World({}, {}, {Obstacle::box({2.0 + 0.5 * thickness, 0.0}, thickness, 6.0, 0.0, 1.0, {}, Layer::kPrior)});
}

// Steps `robot` for `seconds` with `command`, checking after every step that the footprint
// never overlaps an obstacle.
void drive(SimRobot& robot, const Command& command, double seconds) {
  const int steps = static_cast<int>(std::lround(seconds / robot.options().physics_step));
  for (int i = 0; i < steps; ++i) {
    robot.step(command);
    ASSERT_GE(robot.world().footprint_clearance(robot.state().pose, robot.description().footprint), 0.0)
        << "penetration at t = " << robot.state().time;
    ASSERT_GE(robot.clearance(), 0.0);
  }
}

TEST(SimRobot, FollowsTheUnicycleWithItsLimitsInFreeSpace) {
  SimRobot robot(World(), circle_robot(), RobotState{});
  drive(robot, {0.5, 0.0}, 2.0);
  // Accelerates at 1 m/s^2 to 0.5 m/s in 50 steps, then cruises for 150 steps.
  EXPECT_NEAR(robot.state().v, 0.5, 1e-12);
  EXPECT_NEAR(robot.state().pose.x, 0.8775, 1e-9);  // steps at 0.01, 0.02, ... m/s: 0.1275 m, then 0.75 m
  EXPECT_NEAR(robot.path_length(), 0.8775, 1e-9);
  EXPECT_NEAR(robot.state().time, 2.0, 1e-9);
  EXPECT_EQ(robot.collision_count(), 0);
  EXPECT_TRUE(std::isinf(robot.min_clearance()));
  // Requests beyond the limits are clamped.
  drive(robot, {5.0, 9.0}, 1.0);
  EXPECT_NEAR(robot.state().v, 0.5, 1e-12);
  EXPECT_NEAR(robot.state().omega, 1.5, 1e-12);
}

TEST(SimRobot, DrivingIntoAWallCountsOneEventPerContactAndNeverPenetrates) {
  SimRobot robot(wall_world(), circle_robot(0.15), RobotState{});
  drive(robot, {0.5, 0.0}, 10.0);  // reaches the wall after ~4 s, then keeps pushing
  EXPECT_EQ(robot.collision_count(), 1);
  EXPECT_TRUE(robot.in_contact());
  EXPECT_NEAR(robot.state().pose.x, 2.0 - 0.15, 1e-6);
  EXPECT_LE(robot.state().pose.x, 2.0 - 0.15);
  EXPECT_GE(robot.min_clearance(), 0.0);
  EXPECT_NEAR(robot.collisions()[0].pose.x, 1.85, 1e-6);
  EXPECT_EQ(robot.collisions()[0].obstacle, 0);
  EXPECT_GT(robot.collisions()[0].time, 3.5);
  EXPECT_NEAR(robot.path_length(), robot.state().pose.x, 1e-9);

  // Back off (out of contact), then drive in again: a second episode.
  drive(robot, {-0.3, 0.0}, 2.0);
  EXPECT_FALSE(robot.in_contact());
  EXPECT_EQ(robot.collision_count(), 1);
  drive(robot, {0.5, 0.0}, 5.0);
  EXPECT_EQ(robot.collision_count(), 2);
  EXPECT_GE(robot.min_clearance(), 0.0);
}

TEST(SimRobot, ABlockedStepStopsTheRobot) {
  SimRobot robot(wall_world(), circle_robot(0.15), RobotState{{1.8, 0.0, 0.0}, 0.0, 0.0, 0.0});
  drive(robot, {0.5, 0.0}, 0.5);
  EXPECT_TRUE(robot.blocked());
  EXPECT_EQ(robot.state().v, 0.0);
  EXPECT_EQ(robot.state().omega, 0.0);
  EXPECT_EQ(robot.collision_count(), 1);
}

TEST(SimRobot, RectangleHittingAtAnAngleTouchesWithoutOverlap) {
  SimRobot robot(wall_world(), rectangle_robot(0.6, 0.4), RobotState{{0.0, 0.0, 0.5}, 0.0, 0.0, 0.0});
  drive(robot, {0.5, 0.0}, 12.0);
  EXPECT_EQ(robot.collision_count(), 1);
  // The leading corner touches x = 2.
  const Pose2 p = robot.state().pose;
  double max_x = -1e9;
  for (double sx : {-0.3, 0.3})
    for (double sy : {-0.2, 0.2}) max_x = std::max(max_x, p.transform({sx, sy}).x);
  EXPECT_LE(max_x, 2.0 + 1e-12);
  EXPECT_GT(max_x, 2.0 - 1e-6);
}

TEST(SimRobot, TurningInPlaceAgainstAWallIsOneContact) {
  // A 0.6 × 0.4 rectangle 0.25 m from the wall: turning swings its corner into it.
  SimRobot robot(wall_world(), rectangle_robot(0.6, 0.4), RobotState{{1.65, 0.0, M_PI / 2}, 0.0, 0.0, 0.0});
  EXPECT_FALSE(robot.in_contact());
  drive(robot, {0.0, 1.0}, 3.0);
  EXPECT_EQ(robot.collision_count(), 1);
  EXPECT_GE(robot.min_clearance(), 0.0);
}

TEST(SimRobot, FastRobotCannotTunnelThroughAThinWall) {
  RobotDescription fast = circle_robot(0.1);
  fast.max_linear_velocity = 3.0;
  fast.max_linear_acceleration = 100.0;
  SimRobotOptions options;
  options.physics_step = 0.05;  // 0.15 m per step, 15× the wall's thickness
  SimRobot robot(wall_world(0.01), fast, RobotState{}, options);
  drive(robot, {3.0, 0.0}, 3.0);
  EXPECT_LT(robot.state().pose.x, 2.0);
  EXPECT_EQ(robot.collision_count(), 1);
}

TEST(SimRobot, IgnoresLayersItIsNotAskedToTouch) {
  World world({}, {}, {Obstacle::box({2.05, 0.0}, 0.1, 6.0, 0.0, 1.0, {}, Layer::kUnseen)});
  SimRobotOptions prior_only;
  prior_only.layers = LayerSet::only(Layer::kPrior);
  SimRobot ghost(world, circle_robot(), RobotState{}, prior_only);
  for (int i = 0; i < 800; ++i) ghost.step({0.5, 0.0});
  EXPECT_GT(ghost.state().pose.x, 3.0);
  EXPECT_EQ(ghost.collision_count(), 0);
}

TEST(SimRobot, RejectsAStartInsideAnObstacleAndBadOptions) {
  EXPECT_THROW(SimRobot(wall_world(), circle_robot(), RobotState{{2.0, 0.0, 0.0}, 0, 0, 0}), std::invalid_argument);
  SimRobotOptions bad;
  bad.physics_step = 0.0;
  EXPECT_THROW(SimRobot(World(), circle_robot(), RobotState{}, bad), std::invalid_argument);
  bad = SimRobotOptions{};
  bad.release_distance = bad.contact_distance / 2;
  EXPECT_THROW(SimRobot(World(), circle_robot(), RobotState{}, bad), std::invalid_argument);
}

TEST(SimRobot, NonFiniteCommandsStopTheRobot) {
  SimRobot robot(World(), circle_robot(), RobotState{{0, 0, 0}, 0.5, 0.0, 0.0});
  robot.step({std::nan(""), 0.0});
  EXPECT_NEAR(robot.state().v, 0.49, 1e-12);  // decelerating at the limit toward 0
  EXPECT_TRUE(robot.state().is_finite());
}

}  // namespace
}  // namespace saferpath::sim
