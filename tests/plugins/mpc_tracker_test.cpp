// Known-answer tests of the `mpc` tracker: analytic derivatives against finite differences,
// the reference resampling, a closed-form K = 1 solution, closed-loop tracking of a line and a
// circle with the exact unicycle, bounds, back-end agreement, warm start and the failure path.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "../support/plugin_factory.h"
#include "../../plugins/tracker/mpc/reference_resampler.h"
#include "../../plugins/tracker/mpc/unicycle_shooting.h"
#include "saferpath/config_validation.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/tracker.h"
#include "saferpath/unicycle.h"

namespace saferpath {
namespace {

class MpcTrackerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new PluginRegistry(Logger(LogLevel::kOff));
    registry_->load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
  }
  static void TearDownTestSuite() { delete registry_; }

  MpcTrackerTest() {
    robot_.max_linear_velocity = 0.4;
    robot_.min_linear_velocity = 0.0;
    robot_.max_angular_velocity = 1.0;
    robot_.max_linear_acceleration = 1.0;
    robot_.max_angular_acceleration = 3.0;
  }

  std::unique_ptr<Tracker> make(const std::string& yaml, TimeLimits time_limits = TimeLimits::kEnforced) {
    return test::make_plugin<Tracker>(*registry_, robot_, yaml, 0, nullptr, time_limits);
  }

  // Asserts `c` within the velocity limits and reachable from `s` within the acceleration limits.
  void expect_within_limits(const Command& c, const RobotState& s, double dt) const {
    ASSERT_TRUE(c.is_finite());
    EXPECT_GE(c.v, robot_.min_linear_velocity - 1e-9);
    EXPECT_LE(c.v, robot_.max_linear_velocity + 1e-9);
    EXPECT_LE(std::abs(c.omega), robot_.max_angular_velocity + 1e-9);
    EXPECT_LE(std::abs(c.v - s.v), robot_.max_linear_acceleration * dt + 1e-9);
    EXPECT_LE(std::abs(c.omega - s.omega), robot_.max_angular_acceleration * dt + 1e-9);
  }

  static PluginRegistry* registry_;
  RobotDescription robot_;
};
PluginRegistry* MpcTrackerTest::registry_ = nullptr;

Trajectory odom_trajectory(const std::vector<Pose2>& poses) {
  Trajectory t;
  t.frame = Frame::kOdom;
  t.poses = poses;
  return t;
}

// Straight line y = 0 from x = -1 to x = 30, heading 0.
Trajectory line_reference() {
  std::vector<Pose2> p;
  for (int i = 0; i <= 310; ++i) p.push_back({-1.0 + 0.1 * i, 0.0, 0.0});
  return odom_trajectory(p);
}

// Circle of `radius` around (0, radius), CCW from the origin over `turns` of a turn.
Trajectory circle_reference(double radius, double turns) {
  std::vector<Pose2> p;
  const int n = 400;
  for (int i = 0; i <= n; ++i) {
    const double a = -M_PI / 2 + 2.0 * M_PI * turns * i / n;
    p.push_back({radius * std::cos(a), radius + radius * std::sin(a), wrap_angle(a + M_PI / 2)});
  }
  return odom_trajectory(p);
}

mpc::MpcProblem random_problem(int K, std::mt19937_64& rng, std::vector<double>& u) {
  std::uniform_real_distribution<double> pos(-1.0, 1.0), ang(-2.5, 2.5), vel(-0.5, 0.5);
  mpc::MpcProblem p;
  p.horizon = K;
  p.dt = 0.2;
  p.weights.q = {3.0, 5.0, 7.0};
  p.weights.q_terminal = {11.0, 13.0, 17.0};
  p.weights.r = {0.5, 0.7};
  p.weights.r_rate = {1.5, 2.5};
  p.initial = {0.1, -0.2, 0.3};
  p.previous_control = {0.2, -0.3};
  for (int k = 0; k <= K; ++k) p.reference.push_back({pos(rng), pos(rng), ang(rng)});
  u.resize(static_cast<std::size_t>(2 * K));
  for (double& x : u) x = vel(rng) * 2.0;
  p.lower.assign(u.size(), -10.0);
  p.upper.assign(u.size(), 10.0);
  return p;
}

TEST(MpcShooting, GradientAndHessianMatchFiniteDifferences) {
  std::mt19937_64 rng(7);
  for (int K : {1, 2, 5, 10}) {
    std::vector<double> u;
    const mpc::MpcProblem p = random_problem(K, rng, u);
    ASSERT_TRUE(p.is_consistent());
    const int n = p.variables();
    std::vector<double> g(n);
    mpc::cost_and_gradient(p, u.data(), g.data());
    const std::vector<double> H = mpc::cost_hessian(p, u.data());
    const double h = 1e-6;
    for (int i = 0; i < n; ++i) {
      std::vector<double> up = u, um = u;
      up[i] += h;
      um[i] -= h;
      const double fd = (mpc::cost_and_gradient(p, up.data(), nullptr) - mpc::cost_and_gradient(p, um.data(), nullptr)) /
                        (2 * h);
      EXPECT_NEAR(g[i], fd, 1e-5 * std::max(1.0, std::abs(fd))) << "K=" << K << " i=" << i;
      std::vector<double> gp(n), gm(n);
      mpc::cost_and_gradient(p, up.data(), gp.data());
      mpc::cost_and_gradient(p, um.data(), gm.data());
      for (int j = 0; j < n; ++j) {
        const double fdh = (gp[j] - gm[j]) / (2 * h);
        EXPECT_NEAR(H[static_cast<std::size_t>(j) * n + i], fdh, 1e-4 * std::max(1.0, std::abs(fdh)))
            << "K=" << K << " H(" << j << "," << i << ")";
      }
    }
  }
}

TEST(MpcShooting, HeadingErrorIsWrapped) {
  mpc::MpcProblem p;
  p.horizon = 1;
  p.dt = 0.1;
  p.initial = {0.0, 0.0, M_PI - 0.05};
  p.reference = {{0.0, 0.0, -M_PI + 0.05}, {0.0, 0.0, -M_PI + 0.05}};
  p.lower = {-1, -1};
  p.upper = {1, 1};
  p.weights.q = {20.0, 40.0, 20.0};
  p.weights.q_terminal = {20.0, 40.0, 20.0};
  p.weights.r = {0, 0};
  p.weights.r_rate = {0, 0};
  p.previous_control = {0, 0};
  const double u[2] = {0.0, 0.0};
  // Errors are 0.1 rad at x_0 and x_1, not 2 pi - 0.1.
  EXPECT_NEAR(mpc::cost_and_gradient(p, u, nullptr), (20.0 + 20.0) * 0.01, 1e-12);
}

TEST(MpcReference, ResamplesFromTheNearestPointAndHoldsTheLastPose) {
  const std::vector<Pose2> path = {{0, 0, 0}, {1, 0, 0}, {1, 1, M_PI / 2}};
  const mpc::ResampledReference r = mpc::resample_from_nearest(path, {0.55, 0.2}, 0.25, 8);
  ASSERT_EQ(r.poses.size(), 8u);
  EXPECT_NEAR(r.start_arc, 0.55, 1e-12);
  EXPECT_NEAR(r.poses[0].x, 0.55, 1e-12);
  EXPECT_NEAR(r.poses[1].x, 0.80, 1e-12);
  EXPECT_NEAR(r.poses[2].x, 1.0, 1e-12);   // arc 1.05: 0.05 up the second segment
  EXPECT_NEAR(r.poses[2].y, 0.05, 1e-12);
  EXPECT_NEAR(r.poses[2].theta, 0.05 * M_PI / 2, 1e-12);
  EXPECT_NEAR(r.poses[5].y, 0.80, 1e-12);  // arc 1.80
  EXPECT_NEAR(r.poses[6].y, 1.0, 1e-12);   // arc 2.05 > 2: held
  EXPECT_NEAR(r.poses[7].theta, M_PI / 2, 1e-12);
  EXPECT_EQ(r.padded, 2);
  const mpc::ResampledReference single = mpc::resample_from_nearest({{2, 3, 1}}, {0, 0}, 0.1, 3);
  ASSERT_EQ(single.poses.size(), 3u);
  EXPECT_DOUBLE_EQ(single.poses[2].x, 2.0);
}

// The resampler sums arc lengths only as far as it reads them; it must give bit for bit what
// summing the whole path first gives (this reference is that straightforward version).
mpc::ResampledReference whole_path_resample(const std::vector<Pose2>& path, Point2 origin, double spacing, int count) {
  mpc::ResampledReference out;
  const std::size_t segments = path.size() - 1;
  std::vector<double> arc(path.size(), 0.0);
  for (std::size_t i = 0; i < segments; ++i)
    arc[i + 1] = arc[i] + std::hypot(path[i + 1].x - path[i].x, path[i + 1].y - path[i].y);
  double best = INFINITY;
  for (std::size_t i = 0; i < std::max<std::size_t>(segments, 1); ++i) {
    const Pose2& a = path[i];
    const Pose2& b = segments == 0 ? path[i] : path[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double t = len2 > 0.0 ? std::clamp(((origin.x - a.x) * dx + (origin.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    const double d = std::hypot(a.x + t * dx - origin.x, a.y + t * dy - origin.y);
    if (d < best) {
      best = d;
      out.start_arc = arc[i] + t * (arc.size() > i + 1 ? arc[i + 1] - arc[i] : 0.0);
    }
  }
  std::size_t seg = 0;
  for (int k = 0; k < count; ++k) {
    const double s = out.start_arc + k * spacing;
    if (segments == 0 || s >= arc.back()) {
      out.poses.push_back(path.back());
      if (k > 0 && s > arc.back() + 1e-12) ++out.padded;
      continue;
    }
    while (seg + 1 < segments && arc[seg + 1] <= s) ++seg;
    const double len = arc[seg + 1] - arc[seg];
    const double t = std::clamp(len > 0.0 ? (s - arc[seg]) / len : 0.0, 0.0, 1.0);
    const Pose2 &a = path[seg], &b = path[seg + 1];
    out.poses.push_back(
        {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), wrap_angle(a.theta + t * wrap_angle(b.theta - a.theta))});
  }
  return out;
}

TEST(MpcReference, LazyArcLengthsGiveTheWholePathResult) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> step(-0.3, 0.3), angle(-3.0, 3.0), where(-2.0, 6.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Pose2> path{{where(rng), where(rng), angle(rng)}};
    for (int i = 1 + trial % 60; i > 0; --i) {
      const bool repeat = trial % 7 == 0 && i % 5 == 0;  // some zero-length segments
      path.push_back({path.back().x + (repeat ? 0.0 : std::abs(step(rng)) + 0.01),
                      path.back().y + (repeat ? 0.0 : step(rng)), angle(rng)});
    }
    const Point2 origin{where(rng), where(rng) * 0.2};
    const double spacing = trial % 11 == 0 ? 0.0 : 0.02 + 0.001 * trial;
    const int count = 1 + trial % 30;
    const mpc::ResampledReference a = mpc::resample_from_nearest(path, origin, spacing, count);
    const mpc::ResampledReference b = whole_path_resample(path, origin, spacing, count);
    ASSERT_EQ(a.poses.size(), b.poses.size());
    EXPECT_EQ(a.start_arc, b.start_arc) << trial;
    EXPECT_EQ(a.padded, b.padded) << trial;
    for (std::size_t k = 0; k < a.poses.size(); ++k) {
      EXPECT_EQ(a.poses[k].x, b.poses[k].x) << trial << " " << k;
      EXPECT_EQ(a.poses[k].y, b.poses[k].y) << trial << " " << k;
      EXPECT_EQ(a.poses[k].theta, b.poses[k].theta) << trial << " " << k;
    }
  }
}

TEST_F(MpcTrackerTest, HorizonOneMatchesTheClosedFormSolution) {
  // K = 1, dt = 0.5 on the line y = 0 from the robot at rest: x_1 = (v dt, 0, w dt), r_1 = (0.4 * 0.5, 0, 0),
  // J = qf (v dt - 0.2)^2 + r v^2 + r_rate v^2  =>  v* = qf dt 0.2 / (qf dt^2 + r + r_rate) = 2 / 9, w* = 0.
  auto t = make("{plugin: mpc, horizon: 1, dt: 0.5, tolerance: 1e-12}");
  RobotState s;
  const TrackerOutput out = t->track(line_reference(), s);
  ASSERT_TRUE(out.ok) << out.status;
  EXPECT_NEAR(out.command.v, 2.0 / 9.0, 1e-6);
  EXPECT_NEAR(out.command.omega, 0.0, 1e-9);
  ASSERT_EQ(out.predicted.size(), 2u);
  EXPECT_NEAR(out.predicted[1].x, 0.5 * 2.0 / 9.0, 1e-6);
}

TEST_F(MpcTrackerTest, ARobotFrameReferenceIsRefusedWithAStop) {
  // tracker.h takes odom-frame references; a robot-frame one was once converted silently.
  auto t = make("mpc");
  Trajectory robot = line_reference();
  robot.frame = Frame::kRobot;
  RobotState s;
  s.v = 0.2;
  const TrackerOutput out = t->track(robot, s);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.status.find("reference in the robot frame: a tracker takes odom-frame references"), std::string::npos)
      << out.status;
  EXPECT_LT(out.command.v, 0.2);  // decelerating towards a stop
  EXPECT_TRUE(t->track(line_reference(), s).ok);
}

TEST_F(MpcTrackerTest, ClosedLoopTracksAStraightLine) {
  auto t = make("mpc");
  const Trajectory ref = line_reference();
  RobotState s;
  s.pose = {0.0, 0.3, 0.4};  // 0.3 m to the left, heading away from the line
  const double tick = 0.1;
  double previous_error = 1.0;
  for (int i = 0; i < 250; ++i) {
    const TrackerOutput out = t->track(ref, s);
    ASSERT_TRUE(out.ok) << out.status;
    ASSERT_EQ(out.predicted.size(), 11u);
    expect_within_limits(out.command, s, tick);
    s = step_unicycle(s, out.command, robot_, tick);
    if (i >= 10) {  // after the initial turn-in the lateral error only shrinks
      EXPECT_LE(std::abs(s.pose.y), previous_error + 1e-9) << i;
      previous_error = std::abs(s.pose.y);
    }
  }
  // With the official weights (Q = diag(20, 40, 20)) the lateral error decays with a time
  // constant of about 6.5 s at 0.37 m/s: 0.3 m -> < 1 cm after 25 s.
  EXPECT_LT(std::abs(s.pose.y), 0.01);
  EXPECT_LT(std::abs(s.pose.theta), 0.01);
  EXPECT_GT(s.v, 0.35);  // cruising just below max_linear_velocity = 0.4 (control cost R)
  EXPECT_GT(s.pose.x, 8.5);
}

TEST_F(MpcTrackerTest, ClosedLoopTracksACircle) {
  auto t = make("mpc");
  const double radius = 1.0;
  const Trajectory ref = circle_reference(radius, 0.95);
  RobotState s;
  s.pose = {0.0, -0.1, 0.0};  // 0.1 m outside the circle
  const double tick = 0.1;
  double worst = 0.0, travelled = 0.0;
  for (int i = 0; i < 150; ++i) {
    const TrackerOutput out = t->track(ref, s);
    ASSERT_TRUE(out.ok) << out.status;
    expect_within_limits(out.command, s, tick);
    const RobotState next = step_unicycle(s, out.command, robot_, tick);
    travelled += std::hypot(next.pose.x - s.pose.x, next.pose.y - s.pose.y);
    s = next;
    if (i >= 80) worst = std::max(worst, std::abs(std::hypot(s.pose.x, s.pose.y - radius) - radius));
  }
  EXPECT_LT(worst, 0.02);         // radial error from 8 s on (steady state ~1.3 cm inside)
  EXPECT_GT(travelled, 5.0);      // 15 s at ~0.37 m/s, most of the 5.97 m circle
  EXPECT_LT(travelled, 6.0);
  EXPECT_GT(s.v, 0.3);
}

TEST_F(MpcTrackerTest, CommandsRespectTighterParameterBounds) {
  auto t = make("{plugin: mpc, max_linear_velocity: 0.25, max_angular_velocity: 0.5, max_linear_acceleration: 0.5}");
  // Target behind and to the left: saturates omega.
  const Trajectory ref = odom_trajectory({{0, 0, 0}, {-0.5, 1.0, M_PI}, {-1.0, 1.0, M_PI}});
  RobotState s;
  s.v = 0.1;
  for (int i = 0; i < 30; ++i) {
    const TrackerOutput out = t->track(ref, s);
    ASSERT_TRUE(out.ok) << out.status;
    EXPECT_GE(out.command.v, -1e-12);
    EXPECT_LE(out.command.v, 0.25 + 1e-12);
    EXPECT_LE(std::abs(out.command.omega), 0.5 + 1e-12);
    EXPECT_LE(std::abs(out.command.v - s.v), 0.5 * 0.1 + 1e-9);
    s = step_unicycle(s, out.command, robot_, 0.1);
  }
  // Looser parameters than the robot do not loosen the robot's limits.
  auto loose = make("{plugin: mpc, max_linear_velocity: 5.0, max_angular_velocity: 5.0}");
  RobotState fast;
  fast.v = 0.4;
  const TrackerOutput out = loose->track(line_reference(), fast);
  EXPECT_LE(out.command.v, 0.4 + 1e-12);
}

TEST_F(MpcTrackerTest, WrapsTheHeadingErrorAcrossPi) {
  auto t = make("mpc");
  RobotState s;
  s.pose = {0.0, 0.0, -M_PI + 0.05};
  // Reference along heading pi - 0.05 (0.1 rad clockwise of the robot's heading).
  std::vector<Pose2> p;
  for (int i = 0; i < 30; ++i) {
    const double a = M_PI - 0.05;
    p.push_back({0.1 * i * std::cos(a), 0.1 * i * std::sin(a), a});
  }
  const TrackerOutput out = t->track(odom_trajectory(p), s);
  ASSERT_TRUE(out.ok) << out.status;
  EXPECT_LT(out.command.omega, 0.0);        // turns clockwise, the short way
  EXPECT_GT(out.command.omega, -0.3);       // gently; an unwrapped error of 2 pi - 0.1 would saturate
}

TEST_F(MpcTrackerTest, BackEndsConvergeToTheSameSolution) {
  RobotState s;
  s.pose = {0.1, -0.15, 0.2};
  s.v = 0.2;
  s.omega = 0.1;
  const Trajectory ref = circle_reference(1.5, 0.5);
  std::vector<TrackerOutput> outs;
  // Ample time (sanitizer builds run ~10x slower), and a limit would fail rather than pass
  // an early iterate off as the solution.
  for (const char* yaml : {"{plugin: mpc, tolerance: 1e-12, max_iterations: 1000, max_solve_time: 30, "
                           "accept_limit_reached: false}",
                           "{plugin: mpc, backend: ipopt, tolerance: 1e-10, max_solve_time: 30, accept_limit_reached: false}",
                           "{plugin: mpc, backend: ipopt, ipopt_hessian: limited-memory, tolerance: 1e-10, "
                           "max_iterations: 1000, max_solve_time: 30, accept_limit_reached: false}"}) {
    outs.push_back(make(yaml)->track(ref, s));
    ASSERT_TRUE(outs.back().ok) << outs.back().status;
  }
  EXPECT_NE(outs[0].status.find("slsqp"), std::string::npos) << outs[0].status;
  EXPECT_NE(outs[1].status.find("ipopt-exact"), std::string::npos) << outs[1].status;
  EXPECT_NE(outs[2].status.find("ipopt-lbfgs"), std::string::npos) << outs[2].status;
  for (std::size_t b = 1; b < outs.size(); ++b) {
    EXPECT_NEAR(outs[b].command.v, outs[0].command.v, 1e-4) << b;
    EXPECT_NEAR(outs[b].command.omega, outs[0].command.omega, 1e-4) << b;
    ASSERT_EQ(outs[b].predicted.size(), outs[0].predicted.size());
    for (std::size_t k = 0; k < outs[0].predicted.size(); ++k) {
      EXPECT_NEAR(outs[b].predicted[k].x, outs[0].predicted[k].x, 1e-4);
      EXPECT_NEAR(outs[b].predicted[k].y, outs[0].predicted[k].y, 1e-4);
    }
  }
}

TEST_F(MpcTrackerTest, TheTimeLimitBindsOnlyWhereTheRunEnforcesTimeLimits) {
  RobotState s;
  s.pose = {0.1, -0.15, 0.2};
  const Trajectory ref = circle_reference(1.5, 0.5);
  for (const char* backend : {"slsqp", "ipopt"}) {
    const std::string tiny = std::string("{plugin: mpc, backend: ") + backend +
                             ", max_solve_time: 1e-12, accept_limit_reached: false}";
    const std::string none = std::string("{plugin: mpc, backend: ") + backend + ", max_solve_time: 1e6}";
    // Enforced, a limit no solve can meet stops the solver (and with accept_limit_reached
    // false the tracker falls back to decelerating).
    const TrackerOutput stopped = make(tiny, TimeLimits::kEnforced)->track(ref, s);
    EXPECT_FALSE(stopped.ok) << backend << ": " << stopped.status;
    EXPECT_NE(stopped.status.find("solver stopped"), std::string::npos) << stopped.status;
    // Budgets only: the same parameters give exactly the unlimited answer.
    const TrackerOutput budgets = make(tiny, TimeLimits::kBudgetsOnly)->track(ref, s);
    const TrackerOutput unlimited = make(none)->track(ref, s);
    ASSERT_TRUE(budgets.ok) << backend << ": " << budgets.status;
    EXPECT_EQ(budgets.command.v, unlimited.command.v) << backend;
    EXPECT_EQ(budgets.command.omega, unlimited.command.omega) << backend;
    EXPECT_EQ(budgets.status, unlimited.status);
  }
}

TEST_F(MpcTrackerTest, ResetMakesTheNextSolveACleanColdStart) {
  const Trajectory ref = circle_reference(1.0, 0.5);
  RobotState s;
  s.pose = {0.05, -0.05, 0.1};
  auto fresh = make("mpc");
  const TrackerOutput cold = fresh->track(ref, s);
  auto used = make("mpc");
  RobotState moving = s;
  for (int i = 0; i < 5; ++i) moving = step_unicycle(moving, used->track(ref, moving).command, robot_, 0.1);
  used->reset();
  const TrackerOutput again = used->track(ref, s);
  EXPECT_EQ(again.command.v, cold.command.v);
  EXPECT_EQ(again.command.omega, cold.command.omega);
  EXPECT_EQ(again.status, cold.status);
}

TEST_F(MpcTrackerTest, FailuresDecelerateWithinTheLimitsAndSayWhy) {
  auto t = make("mpc");
  RobotState s;
  s.v = 0.3;
  s.omega = 0.5;
  Trajectory bad = line_reference();
  bad.poses[5].y = std::nan("");
  TrackerOutput out = t->track(bad, s);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.status.find("non-finite reference"), std::string::npos) << out.status;
  EXPECT_NEAR(out.command.v, 0.3 - 1.0 * 0.1, 1e-12);      // max_linear_acceleration * dt
  EXPECT_NEAR(out.command.omega, 0.5 - 3.0 * 0.1, 1e-12);  // max_angular_acceleration * dt
  EXPECT_TRUE(out.predicted.empty());

  out = t->track(Trajectory{}, s);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.status.find("empty reference"), std::string::npos);

  RobotState nan_state = s;
  nan_state.v = std::numeric_limits<double>::infinity();
  out = t->track(line_reference(), nan_state);
  EXPECT_FALSE(out.ok);
  EXPECT_EQ(out.command.v, 0.0);
  EXPECT_EQ(out.command.omega, 0.0);

  // A solver stopped by its iteration limit counts as a failure when so configured.
  for (const char* yaml : {"{plugin: mpc, max_iterations: 1, accept_limit_reached: false}",
                           "{plugin: mpc, backend: ipopt, max_iterations: 1, accept_limit_reached: false}"}) {
    auto limited = make(yaml);
    RobotState off;
    off.pose = {0.0, 0.5, 1.0};
    off.v = 0.05;
    out = limited->track(line_reference(), off);
    EXPECT_FALSE(out.ok) << yaml;
    EXPECT_NE(out.status.find("iteration limit"), std::string::npos) << out.status;
    EXPECT_NEAR(out.command.v, 0.0, 1e-12);  // 0.05 decelerates to 0 within 0.1 s
    EXPECT_NEAR(out.command.omega, 0.0, 1e-12);
  }
  // After a failure the tracker recovers on good input.
  out = t->track(line_reference(), RobotState{});
  EXPECT_TRUE(out.ok) << out.status;
}

}  // namespace
}  // namespace saferpath
