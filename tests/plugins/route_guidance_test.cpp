// Known-answer tests of the `route` guidance: the OMPL planner on a prior map (compiled in
// directly) and the plugin through the registry.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numeric>
#include <thread>

#include "../support/plugin_factory.h"
#include "route_parameters.h"
#include "route_planner.h"
#include "saferpath/config_validation.h"
#include "saferpath/guidance_source.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/sim/world_prior_map.h"

namespace saferpath {
namespace {

using sim::Layer;
using sim::Obstacle;

constexpr double kRequired = 0.15 + 0.05;  // default footprint radius + default clearance_margin

sim::Obstacle wall(Point2 centre, double size_x, double size_y) {
  return Obstacle::box(centre, size_x, size_y, 0.0, 1.0, {}, Layer::kPrior);
}

// A wall across x = 2.5 from y = -3 to 3 with a gap for y in [0.8, 1.6]; start (0, 0), goal (5, 0).
std::shared_ptr<const PriorMap> wall_gap_map() {
  return std::make_shared<sim::WorldPriorMap>(
      sim::World({}, {}, {wall({2.5, -1.1}, 0.2, 3.8), wall({2.5, 2.3}, 0.2, 1.4)}));
}
// A 1 m × 1.6 m box between start (0, 0) and goal (5, 0).
std::shared_ptr<const PriorMap> box_map() {
  return std::make_shared<sim::WorldPriorMap>(sim::World({}, {}, {wall({2.5, 0.2}, 1.0, 1.6)}));
}
// One obstacle far from the straight line (0, 0) → (5, 0).
std::shared_ptr<const PriorMap> open_map() {
  return std::make_shared<sim::WorldPriorMap>(sim::World({}, {}, {wall({2.5, 4.0}, 1.0, 1.0)}));
}

// Every point of the polyline, sampled every 5 mm, keeps prior clearance >= required.
double min_dense_clearance(const PriorMap& map, const std::vector<Point2>& path) {
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil(norm(path[i + 1] - path[i]) / 0.005)));
    for (int k = 0; k <= n; ++k)
      lowest = std::min(lowest, map.clearance(path[i] + (static_cast<double>(k) / n) * (path[i + 1] - path[i])));
  }
  return lowest;
}

route::PlannerSettings settings() {
  route::PlannerSettings s = route::planner_defaults();
  s.required_clearance = kRequired;
  s.max_iterations = 3000;
  return s;
}

TEST(RoutePlanner, AvoidsTheWallThroughItsGapAndReachesTheGoal) {
  const auto map = wall_gap_map();
  const route::PlanResult r = route::plan_route(*map, {0, 0}, {5, 0}, settings(), 7, Logger(LogLevel::kOff));
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_GE(min_dense_clearance(*map, r.path), kRequired);
  EXPECT_NEAR(norm(r.path.front() - Point2{0, 0}), 0.0, 1e-12);
  EXPECT_NEAR(norm(r.path.back() - Point2{5, 0}), 0.0, 1e-12);
  bool through_gap = false;
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
    if ((r.path[i].x - 2.5) * (r.path[i + 1].x - 2.5) <= 0.0) {
      through_gap = r.path[i].y > 0.8 + kRequired - 0.01 && r.path[i].y < 1.6 - kRequired + 0.01;
      break;
    }
  }
  EXPECT_TRUE(through_gap);
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) EXPECT_LE(norm(r.path[i + 1] - r.path[i]), 0.05 + 1e-12);
  // Much shorter than a detour around the wall's ends (the shortest route is ~ 5.6 m).
  EXPECT_LT(r.length, 6.5);
}

TEST(RoutePlanner, AvoidsABoxBetweenStartAndGoal) {
  const auto map = box_map();
  for (const char* planner : {"rrtstar", "rrtsharp"}) {
    route::PlannerSettings s = settings();
    s.planner = planner;
    const route::PlanResult r = route::plan_route(*map, {0, 0}, {5, 0}, s, 3, Logger(LogLevel::kOff));
    ASSERT_TRUE(r.ok) << planner << ": " << r.message;
    EXPECT_GE(min_dense_clearance(*map, r.path), kRequired) << planner;
    EXPECT_NEAR(norm(r.path.back() - Point2{5, 0}), 0.0, 1e-12) << planner;
    EXPECT_LT(r.length, 6.5) << planner;
  }
}

TEST(RoutePlanner, OmplMessagesGoToTheLoggerNotStdout) {
  std::vector<std::string> lines;
  const Logger logger([&lines](LogLevel, const std::string&, const std::string& m) { lines.push_back(m); }, LogLevel::kDebug);
  testing::internal::CaptureStdout();
  const route::PlanResult r = route::plan_route(*box_map(), {0, 0}, {5, 0}, settings(), 3, logger);
  const std::string out = testing::internal::GetCapturedStdout();
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(out, "");
  bool routed = false;
  for (const std::string& l : lines) routed = routed || l.rfind("OMPL: ", 0) == 0;
  EXPECT_TRUE(routed);
}

TEST(RoutePlanner, SameSeedSamePathAndOtherSeedsDiffer) {
  const auto map = wall_gap_map();
  const route::PlannerSettings s = settings();
  const Logger off(LogLevel::kOff);
  const route::PlanResult a = route::plan_route(*map, {0, 0}, {5, 0}, s, 11, off);
  const route::PlanResult b = route::plan_route(*map, {0, 0}, {5, 0}, s, 11, off);
  ASSERT_TRUE(a.ok && b.ok);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].x, b.path[i].x);
    EXPECT_EQ(a.path[i].y, b.path[i].y);
  }
  // Two plans with the same seed running at once in two threads give the same path too (every
  // OMPL random stream involved is seeded per instance, not from OMPL's global generator).
  route::PlanResult t1, t2;
  std::thread first([&] { t1 = route::plan_route(*map, {0, 0}, {5, 0}, s, 11, off); });
  std::thread second([&] { t2 = route::plan_route(*map, {0, 0}, {5, 0}, s, 11, off); });
  first.join();
  second.join();
  for (const route::PlanResult* t : {&t1, &t2}) {
    ASSERT_EQ(t->path.size(), a.path.size());
    for (std::size_t i = 0; i < a.path.size(); ++i) {
      EXPECT_EQ(t->path[i].x, a.path[i].x);
      EXPECT_EQ(t->path[i].y, a.path[i].y);
    }
  }
  bool some_differ = false;
  for (std::uint64_t seed : {12u, 13u, 14u}) {
    const route::PlanResult c = route::plan_route(*map, {0, 0}, {5, 0}, s, seed, off);
    ASSERT_TRUE(c.ok);
    some_differ = some_differ || c.path.size() != a.path.size() || c.length != a.length;
  }
  EXPECT_TRUE(some_differ);
}

TEST(RoutePlanner, ReportsUnreachableGoalsAndBlockedEnds) {
  // The goal (5, 0) inside a closed square room of walls.
  const auto closed = std::make_shared<sim::WorldPriorMap>(sim::World(
      {}, {}, {wall({5, 1}, 2.2, 0.2), wall({5, -1}, 2.2, 0.2), wall({4, 0}, 0.2, 2.2), wall({6, 0}, 0.2, 2.2)}));
  route::PlannerSettings s = settings();
  s.max_iterations = 300;
  const route::PlanResult r = route::plan_route(*closed, {0, 0}, {5, 0}, s, 1, Logger(LogLevel::kOff));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("no collision-free route"), std::string::npos) << r.message;
  const route::PlanResult inside = route::plan_route(*closed, {0, 0}, {4.05, 0}, s, 1, Logger(LogLevel::kOff));
  EXPECT_FALSE(inside.ok);
  EXPECT_NE(inside.message.find("goal is too close"), std::string::npos) << inside.message;
}

TEST(RoutePlanner, SegmentCheckIsSoundAndConservativeByAtMostHalfTheResolution) {
  const auto map = box_map();  // box x in [2, 3], y in [-0.6, 1.0]; required 0.2
  EXPECT_FALSE(route::segment_clear(*map, {0, 0}, {5, 0}, kRequired, 0.02));
  EXPECT_FALSE(route::segment_clear(*map, {0, -0.79}, {5, -0.79}, kRequired, 0.001));  // clearance 0.19
  EXPECT_TRUE(route::segment_clear(*map, {0, -0.815}, {5, -0.815}, kRequired, 0.02));  // 0.015 to spare
  // 0.005 to spare along the box face: rejected at resolution 0.02 (> 2 * 0.005), accepted at 0.005.
  EXPECT_FALSE(route::segment_clear(*map, {0, -0.805}, {5, -0.805}, kRequired, 0.02));
  EXPECT_TRUE(route::segment_clear(*map, {0, -0.805}, {5, -0.805}, kRequired, 0.005));
  // Cutting the box's corner: the ends are clear, the middle is not.
  EXPECT_FALSE(route::segment_clear(*map, {1.5, -0.5}, {2.3, -0.9}, kRequired, 0.3));
}

class RouteGuidanceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new PluginRegistry(Logger(LogLevel::kOff));
    registry_->load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
  }
  static void TearDownTestSuite() { delete registry_; }

  std::unique_ptr<GuidanceSource> make(const std::string& yaml, const MissionContext* mission, std::uint64_t seed = 5) {
    return test::make_plugin<GuidanceSource>(*registry_, robot_, yaml, seed, mission);
  }

  static MissionContext mission(std::shared_ptr<const PriorMap> map, Pose2 start = {0, 0, 0}, Point2 goal = {5, 0}) {
    MissionContext m;
    m.start = start;
    m.goal = goal;
    m.goal_tolerance = 0.3;
    m.prior = std::move(map);
    return m;
  }

  static Observation at(Pose2 pose, double time = 0.0) {
    Observation o;
    o.state.pose = pose;
    o.time = time;
    return o;
  }

  static PluginRegistry* registry_;
  RobotDescription robot_;  // circle of radius 0.15, max 0.2 m/s
};
PluginRegistry* RouteGuidanceTest::registry_ = nullptr;

TEST_F(RouteGuidanceTest, WaypointsAreInTheRobotFrameAtTheConfiguredSpacing) {
  const MissionContext m = mission(open_map());
  auto g = make("{plugin: route, waypoints: 6, spacing: 0.3, nominal_speed: 0.5}", &m);
  // The route is the straight line y = 0; the robot stands on it at x = 2 facing +y, so the
  // route ahead lies along the robot's -y axis.
  const Pose2 pose{2.0, 0.0, M_PI / 2};
  const Guidance out = g->propose(at(pose));
  ASSERT_EQ(out.status, Guidance::Status::kOk) << out.message;
  EXPECT_EQ(out.trajectory.frame, Frame::kRobot);
  EXPECT_DOUBLE_EQ(out.trajectory.capture_pose.theta, pose.theta);
  EXPECT_DOUBLE_EQ(out.trajectory.dt, 0.3 / 0.5);
  ASSERT_EQ(out.trajectory.size(), 7u);
  EXPECT_EQ(out.trajectory.poses[0].x, 0.0);
  EXPECT_EQ(out.trajectory.poses[0].y, 0.0);
  for (std::size_t k = 1; k < 7; ++k) {
    EXPECT_NEAR(out.trajectory.poses[k].x, 0.0, 1e-9) << k;
    EXPECT_NEAR(out.trajectory.poses[k].y, -0.3 * static_cast<double>(k), 1e-9) << k;
    EXPECT_NEAR(out.trajectory.poses[k].theta, -M_PI / 2, 1e-9) << k;
  }
  EXPECT_FALSE(out.goal_reached);
  // Odom round trip: the waypoints lie on the route.
  for (const Pose2& p : out.trajectory.to_odom().poses) EXPECT_NEAR(p.y, 0.0, 1e-9);
}

TEST_F(RouteGuidanceTest, SpacingHoldsOnACurvedRouteAndTheRouteKeepsClear) {
  const MissionContext m = mission(wall_gap_map());
  auto g = make("{plugin: route, waypoints: 8, spacing: 0.2}", &m);
  Pose2 pose = m.start;
  bool reached = false;
  int frames = 0;
  for (; frames < 200 && !reached; ++frames) {
    const Guidance out = g->propose(at(pose, 0.1 * frames));
    ASSERT_EQ(out.status, Guidance::Status::kOk) << out.message;
    ASSERT_GE(out.trajectory.size(), 2u);
    EXPECT_EQ(out.trajectory.poses[0].x, 0.0);
    EXPECT_EQ(out.trajectory.poses[0].y, 0.0);
    EXPECT_DOUBLE_EQ(out.trajectory.dt, 0.2 / robot_.max_linear_velocity);
    const Trajectory odom = out.trajectory.to_odom();
    for (std::size_t k = 1; k < odom.size(); ++k) {
      EXPECT_GE(m.prior->clearance(odom.poses[k].position()), kRequired - 1e-9);
      const bool last_is_goal = k + 1 == odom.size() && norm(odom.poses[k].position() - Point2{5, 0}) < 1e-9;
      if (!last_is_goal) {  // the route's end may come sooner than a full spacing
        EXPECT_NEAR(norm(odom.poses[k].position() - odom.poses[k - 1].position()), 0.2, 1e-9);
      }
    }
    reached = out.goal_reached;
    // Walk: the robot moves to the first waypoint, facing along the guidance.
    pose = odom.poses[1];
  }
  EXPECT_TRUE(reached);
  EXPECT_LE(norm(pose.position() - Point2{5, 0}), 0.3 + 0.2);
  EXPECT_LT(frames, 40);  // ~5.6 m at 0.2 m per frame
}

TEST_F(RouteGuidanceTest, ProgressOnlyMovesForward) {
  const MissionContext m = mission(open_map());
  auto g = make("{plugin: route, waypoints: 3, spacing: 0.25}", &m);
  Guidance out;
  double previous = -1.0;
  for (double x = 0.0; x <= 3.0 + 1e-9; x += 0.5) {
    out = g->propose(at({x, 0.0, 0.0}));
    const double ahead = out.trajectory.to_odom().poses[1].x;
    EXPECT_NEAR(ahead, x + 0.25, 1e-9);
    EXPECT_GT(ahead, previous);
    previous = ahead;
  }
  // Pushed back to x = 1: the guidance leads to the progress point (3, 0), never behind it.
  out = g->propose(at({1.0, 0.0, 0.0}));
  const Trajectory odom = out.trajectory.to_odom();
  EXPECT_NEAR(odom.poses[1].x, 3.0, 1e-9);
  EXPECT_NEAR(odom.poses[2].x, 3.25, 1e-9);
  // Moving on forward continues from there.
  out = g->propose(at({3.5, 0.0, 0.0}));
  EXPECT_NEAR(out.trajectory.to_odom().poses[1].x, 3.75, 1e-9);
}

TEST_F(RouteGuidanceTest, GoalReachedWithinTheMissionTolerance) {
  const MissionContext m = mission(open_map());
  auto g = make("route", &m);
  for (double x = 0.0; x < 4.6; x += 0.5) EXPECT_FALSE(g->propose(at({x, 0.0, 0.0})).goal_reached) << x;
  const Guidance near = g->propose(at({4.8, 0.1, 0.0}));  // 0.22 m from the goal, tolerance 0.3
  EXPECT_TRUE(near.goal_reached);
  EXPECT_EQ(near.status, Guidance::Status::kOk);
  const Guidance at_goal = g->propose(at({5.0, 0.0, 0.0}));
  EXPECT_TRUE(at_goal.goal_reached);
  EXPECT_EQ(at_goal.trajectory.size(), 1u);  // nothing left ahead
}

TEST_F(RouteGuidanceTest, SameSeedSameGuidanceAndResetReplansIdentically) {
  const MissionContext m = mission(wall_gap_map());
  const std::string yaml = "{plugin: route, spacing: 0.5, waypoints: 12}";
  auto a = make(yaml, &m, 21);
  auto b = make(yaml, &m, 21);
  const Pose2 poses[] = {{0, 0, 0}, {1.0, 0.3, 0.3}, {2.0, 0.9, 0.5}};
  std::vector<Guidance> first;
  for (const Pose2& p : poses) {
    const Guidance ga = a->propose(at(p)), gb = b->propose(at(p));
    ASSERT_EQ(ga.trajectory.size(), gb.trajectory.size());
    for (std::size_t k = 0; k < ga.trajectory.size(); ++k) {
      EXPECT_EQ(ga.trajectory.poses[k].x, gb.trajectory.poses[k].x);
      EXPECT_EQ(ga.trajectory.poses[k].y, gb.trajectory.poses[k].y);
    }
    first.push_back(ga);
  }
  a->reset();
  for (std::size_t i = 0; i < 3; ++i) {
    const Guidance again = a->propose(at(poses[i]));
    ASSERT_EQ(again.trajectory.size(), first[i].trajectory.size());
    for (std::size_t k = 0; k < again.trajectory.size(); ++k) EXPECT_EQ(again.trajectory.poses[k].y, first[i].trajectory.poses[k].y);
  }
}

TEST_F(RouteGuidanceTest, ZeroImperfectionsAreExactAndHeadingBiasRotates) {
  const MissionContext m = mission(open_map());
  auto exact = make("route", &m);
  auto zeros = make("{plugin: route, lateral_noise: 0, noise_correlation_time: 0.2, heading_bias: 0, drop_probability: 0, latency: 0}", &m, 99);
  auto biased = make("{plugin: route, heading_bias: 0.1}", &m);
  for (int i = 0; i < 20; ++i) {
    const Pose2 pose{0.1 * i, 0.0, 0.0};
    const Guidance e = exact->propose(at(pose, 0.1 * i)), z = zeros->propose(at(pose, 0.1 * i));
    const Guidance b = biased->propose(at(pose, 0.1 * i));
    ASSERT_EQ(e.trajectory.size(), 9u);
    ASSERT_EQ(z.trajectory.size(), 9u);
    for (std::size_t k = 0; k < 9; ++k) {
      EXPECT_NEAR(e.trajectory.poses[k].x, 0.25 * static_cast<double>(k), 1e-9);
      EXPECT_NEAR(e.trajectory.poses[k].y, 0.0, 1e-9);
      EXPECT_NEAR(z.trajectory.poses[k].x, e.trajectory.poses[k].x, 1e-12);
      EXPECT_NEAR(z.trajectory.poses[k].y, e.trajectory.poses[k].y, 1e-12);
      EXPECT_NEAR(b.trajectory.poses[k].x, std::cos(0.1) * 0.25 * static_cast<double>(k), 1e-9);
      EXPECT_NEAR(b.trajectory.poses[k].y, std::sin(0.1) * 0.25 * static_cast<double>(k), 1e-9);
    }
  }
}

TEST_F(RouteGuidanceTest, LateralNoiseHasTheConfiguredStatistics) {
  const MissionContext m = mission(open_map());
  auto g = make("{plugin: route, waypoints: 2, lateral_noise: 0.1, noise_correlation_time: 1.0}", &m);
  std::vector<double> e;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Guidance out = g->propose(at({0.0, 0.0, 0.0}, 0.1 * i));
    ASSERT_EQ(out.trajectory.size(), 3u);
    EXPECT_NEAR(out.trajectory.poses[0].y, 0.0, 0.0);
    EXPECT_NEAR(out.trajectory.poses[1].y, out.trajectory.poses[2].y, 1e-9);  // a lateral shift
    EXPECT_FALSE(out.perturbed);  // continuous noise is not an episode
    e.push_back(out.trajectory.poses[1].y);
  }
  const double mean = std::accumulate(e.begin(), e.end(), 0.0) / n;
  double var = 0.0, lag = 0.0;
  for (int i = 0; i < n; ++i) var += (e[i] - mean) * (e[i] - mean);
  for (int i = 0; i + 1 < n; ++i) lag += (e[i] - mean) * (e[i + 1] - mean);
  EXPECT_NEAR(mean, 0.0, 0.02);
  EXPECT_NEAR(std::sqrt(var / n), 0.1, 0.01);
  EXPECT_NEAR(lag / var, std::exp(-0.1 / 1.0), 0.02);
}

TEST_F(RouteGuidanceTest, DetoursHaveTheConfiguredRateDurationAndShift) {
  // Frames every 0.1 s; a detour lasts 1 s (10 frames) and shifts by 0.15..0.3 m to one side.
  const MissionContext m = mission(open_map());
  auto g = make("{plugin: route, waypoints: 2, detour_rate: 0.1, detour_duration: 1.0, detour_offset: 0.3}", &m);
  const int n = 20000;
  int detours = 0, shifted = 0, run = 0;
  double previous = 0.0;
  for (int i = 0; i < n; ++i) {
    const Guidance out = g->propose(at({0.0, 0.0, 0.0}, 0.1 * i));
    ASSERT_EQ(out.trajectory.size(), 3u);
    const double y = out.trajectory.poses[1].y;
    EXPECT_NEAR(out.trajectory.poses[2].y, y, 1e-9);  // a lateral shift of the whole guidance
    EXPECT_EQ(out.perturbed, y != 0.0);                // marked exactly while a detour lasts
    if (y != 0.0) {
      EXPECT_GE(std::abs(y), 0.15 - 1e-12);
      EXPECT_LE(std::abs(y), 0.3 + 1e-12);
      if (previous == 0.0) ++detours;
      if (previous != 0.0) {
        EXPECT_EQ(y, previous);  // constant within a detour
      }
      ++shifted;
      ++run;
    } else {
      if (previous != 0.0) {
        EXPECT_EQ(run, 10);  // each detour lasts 1 s
      }
      run = 0;
    }
    previous = y;
  }
  // Detours start at 0.1 per second of time between detours: 2000 s minus the time spent in
  // them, one per ~11 s.
  const double free_time = 0.1 * (n - shifted);
  EXPECT_NEAR(detours / free_time, 0.1, 0.02);
}

TEST_F(RouteGuidanceTest, TurnsAwayRotateTheGuidanceAboutTheRobotAtTheConfiguredRate) {
  // Frames every 0.1 s; a turn away lasts 1 s and rotates the waypoints by 1.5..3 rad to one side.
  const MissionContext m = mission(open_map());
  auto g = make("{plugin: route, waypoints: 2, spin_rate: 0.1, spin_duration: 1.0, spin_angle: 3.0}", &m);
  const Guidance straight = make("{plugin: route, waypoints: 2}", &m)->propose(at({0.0, 0.0, 0.0}, 0.0));
  const Point2 ahead = straight.trajectory.poses[2].position();
  const int n = 20000;
  int turns = 0, turned = 0, run = 0;
  double previous = 0.0;
  for (int i = 0; i < n; ++i) {
    const Guidance out = g->propose(at({0.0, 0.0, 0.0}, 0.1 * i));
    ASSERT_EQ(out.trajectory.size(), 3u);
    const Point2 p = out.trajectory.poses[2].position();
    EXPECT_NEAR(norm(p), norm(ahead), 1e-9);  // a rotation about the robot: distances kept
    const double angle = std::atan2(p.y, p.x) - std::atan2(ahead.y, ahead.x);
    const double a = std::atan2(std::sin(angle), std::cos(angle));
    EXPECT_EQ(out.perturbed, std::abs(a) > 1e-9);  // marked exactly while a turn lasts
    if (std::abs(a) > 1e-9) {
      EXPECT_GE(std::abs(a), 1.5 - 1e-9);
      if (previous == 0.0) ++turns;
      if (previous != 0.0) {
        EXPECT_NEAR(a, previous, 1e-9);  // constant within a turn
      }
      ++turned;
      ++run;
      previous = a;
    } else {
      if (previous != 0.0) {
        EXPECT_EQ(run, 10);  // each turn lasts 1 s
      }
      run = 0;
      previous = 0.0;
    }
  }
  const double free_time = 0.1 * (n - turned);
  EXPECT_NEAR(turns / free_time, 0.1, 0.02);
}

TEST_F(RouteGuidanceTest, DroppedFramesHaveTheConfiguredRate) {
  const MissionContext m = mission(open_map());
  auto g = make("{plugin: route, drop_probability: 0.3}", &m);
  int dropped = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const Guidance out = g->propose(at({0.0, 0.0, 0.0}, 0.1 * i));
    if (out.status == Guidance::Status::kNoGuidance) {
      ++dropped;
      EXPECT_FALSE(out.message.empty());
    } else {
      EXPECT_EQ(out.status, Guidance::Status::kOk);
    }
  }
  EXPECT_NEAR(static_cast<double>(dropped) / n, 0.3, 0.03);
}

TEST_F(RouteGuidanceTest, LatencyEmitsTheGuidanceOfAnOlderPose) {
  const MissionContext m = mission(wall_gap_map());
  auto late = make("{plugin: route, latency: 0.5}", &m);  // 4 frames of 0.125 s
  auto exact = make("route", &m);
  std::vector<Pose2> poses;
  for (int i = 0; i < 30; ++i) poses.push_back({0.1 * i, 0.02 * i, 0.03 * i});
  for (int i = 0; i < 30; ++i) {
    const Guidance l = late->propose(at(poses[i], 0.125 * i));
    const Guidance e = exact->propose(at(poses[std::max(0, i - 4)], 0.125 * i));
    ASSERT_EQ(l.trajectory.size(), e.trajectory.size());
    EXPECT_DOUBLE_EQ(l.trajectory.capture_pose.x, poses[i].x);
    for (std::size_t k = 0; k < l.trajectory.size(); ++k) {
      EXPECT_NEAR(l.trajectory.poses[k].x, e.trajectory.poses[k].x, 1e-12) << i << " " << k;
      EXPECT_NEAR(l.trajectory.poses[k].y, e.trajectory.poses[k].y, 1e-12) << i << " " << k;
    }
  }
}

TEST_F(RouteGuidanceTest, MissingMissionGoalOrMapIsAClearError) {
  auto none = make("route", nullptr);
  try {
    none->propose(at({0, 0, 0}));
    ADD_FAILURE() << "expected an exception";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("needs a mission"), std::string::npos) << e.what();
  }
  MissionContext no_map = mission(nullptr);
  auto m1 = make("route", &no_map);
  EXPECT_THROW(m1->propose(at({0, 0, 0})), std::runtime_error);
  MissionContext no_goal = mission(open_map());
  no_goal.goal.reset();
  auto m2 = make("route", &no_goal);
  EXPECT_THROW(m2->propose(at({0, 0, 0})), std::runtime_error);
}

TEST_F(RouteGuidanceTest, PlanningFailureIsAFailedStatusWithAMessage) {
  const MissionContext m = mission(box_map(), {0, 0, 0}, {2.5, 0.0});  // goal inside the box
  auto g = make("route", &m);
  for (int i = 0; i < 2; ++i) {
    const Guidance out = g->propose(at({0, 0, 0}));
    EXPECT_EQ(out.status, Guidance::Status::kFailed);
    EXPECT_NE(out.message.find("route planning failed"), std::string::npos) << out.message;
  }
}

}  // namespace
}  // namespace saferpath
