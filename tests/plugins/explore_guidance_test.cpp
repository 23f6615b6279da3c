// Known-answer tests of the `explore` guidance (through the registry).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "../support/plugin_factory.h"
#include "saferpath/config_validation.h"
#include "saferpath/guidance_source.h"
#include "saferpath/plugin_registry.h"

namespace saferpath {
namespace {

class ExploreGuidanceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new PluginRegistry(Logger(LogLevel::kOff));
    registry_->load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
  }
  static void TearDownTestSuite() { delete registry_; }

  std::unique_ptr<GuidanceSource> make(const std::string& yaml, std::uint64_t seed = 5) {
    return test::make_plugin<GuidanceSource>(*registry_, robot_, yaml, seed);  // no mission: explore needs none
  }

  static Observation at(double time, Pose2 pose = {1.0, -2.0, 0.7}) {
    Observation o;
    o.state.pose = pose;
    o.time = time;
    return o;
  }

  // Direction of segment k (from pose k to pose k + 1).
  static double direction(const Trajectory& t, std::size_t k) {
    return std::atan2(t.poses[k + 1].y - t.poses[k].y, t.poses[k + 1].x - t.poses[k].x);
  }

  static PluginRegistry* registry_;
  RobotDescription robot_;
};
PluginRegistry* ExploreGuidanceTest::registry_ = nullptr;

TEST_F(ExploreGuidanceTest, ArcsAreSpacedBoundedSmoothAndInTheRobotFrame) {
  const double spacing = 0.3, kmax = 0.8;
  auto g = make("{plugin: explore, waypoints: 10, spacing: 0.3, max_curvature: 0.8, curvature_std: 3.0, "
                "nominal_speed: 0.6}");
  const double max_turn = 2.0 * std::asin(0.5 * spacing * kmax);  // heading change per waypoint
  double largest = 0.0;
  for (int i = 0; i < 500; ++i) {
    const Guidance out = g->propose(at(0.1 * i));
    ASSERT_EQ(out.status, Guidance::Status::kOk);
    const Trajectory& t = out.trajectory;
    ASSERT_EQ(t.size(), 11u);
    EXPECT_EQ(t.frame, Frame::kRobot);
    EXPECT_DOUBLE_EQ(t.capture_pose.x, 1.0);
    EXPECT_DOUBLE_EQ(t.dt, 0.3 / 0.6);
    EXPECT_EQ(t.poses[0].x, 0.0);
    EXPECT_EQ(t.poses[0].y, 0.0);
    // Tangent to the robot's heading at the origin: the first chord turns by half a step.
    const double turn = wrap_angle(direction(t, 1) - direction(t, 0));
    EXPECT_NEAR(direction(t, 0), 0.5 * turn, 1e-9);
    EXPECT_GT(t.poses[1].x, 0.0);  // forward
    for (std::size_t k = 0; k + 1 < t.size(); ++k) {
      EXPECT_NEAR(norm(t.poses[k + 1].position() - t.poses[k].position()), spacing, 1e-9);
      if (k + 2 < t.size()) {
        const double dk = wrap_angle(direction(t, k + 1) - direction(t, k));
        EXPECT_NEAR(dk, turn, 1e-9);  // a circular arc: equal turns
        EXPECT_LE(std::abs(dk), max_turn + 1e-12);
      }
    }
    // Curvature of the circle through the points: 2 sin(turn / 2) / spacing.
    const double kappa = 2.0 * std::sin(0.5 * std::abs(turn)) / spacing;
    EXPECT_LE(kappa, kmax + 1e-9);
    largest = std::max(largest, kappa);
  }
  EXPECT_GT(largest, 0.5 * kmax);  // the bound is actually exercised with a large std
}

TEST_F(ExploreGuidanceTest, CurvatureIsTemporallyCorrelatedAndSeeded) {
  const std::string yaml = "{plugin: explore, curvature_std: 0.3, correlation_time: 2.0}";
  auto a = make(yaml, 3), b = make(yaml, 3), c = make(yaml, 4);
  std::vector<double> ka;
  bool differs = false;
  for (int i = 0; i < 3000; ++i) {
    const Guidance ga = a->propose(at(0.1 * i)), gb = b->propose(at(0.1 * i)), gc = c->propose(at(0.1 * i));
    for (std::size_t k = 0; k < ga.trajectory.size(); ++k) {
      EXPECT_EQ(ga.trajectory.poses[k].x, gb.trajectory.poses[k].x);
      EXPECT_EQ(ga.trajectory.poses[k].y, gb.trajectory.poses[k].y);
    }
    differs = differs || ga.trajectory.poses.back().y != gc.trajectory.poses.back().y;
    const Trajectory& t = ga.trajectory;
    const double turn = wrap_angle(direction(t, 1) - direction(t, 0));
    ka.push_back((turn < 0 ? -1.0 : 1.0) * 2.0 * std::sin(0.5 * std::abs(turn)) / 0.25);
  }
  EXPECT_TRUE(differs);
  double mean = 0.0;
  for (double k : ka) mean += k;
  mean /= static_cast<double>(ka.size());
  double var = 0.0, lag = 0.0;
  for (std::size_t i = 0; i < ka.size(); ++i) var += (ka[i] - mean) * (ka[i] - mean);
  for (std::size_t i = 0; i + 1 < ka.size(); ++i) lag += (ka[i] - mean) * (ka[i + 1] - mean);
  EXPECT_GT(lag / var, 0.9);  // exp(-0.1 / 2) = 0.95 before the (near-linear) bound
  EXPECT_GT(std::sqrt(var / static_cast<double>(ka.size())), 0.1);  // it does wander

  // reset() restarts the same stream.
  a->reset();
  const Guidance again = a->propose(at(0.0));
  auto fresh = make(yaml, 3);
  const Guidance first = fresh->propose(at(0.0));
  EXPECT_EQ(again.trajectory.poses.back().y, first.trajectory.poses.back().y);
}

TEST_F(ExploreGuidanceTest, ZeroStdIsStraightAhead) {
  auto g = make("{plugin: explore, curvature_std: 0, waypoints: 4, spacing: 0.5}");
  const Guidance out = g->propose(at(0.0));
  ASSERT_EQ(out.trajectory.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_DOUBLE_EQ(out.trajectory.poses[k].x, 0.5 * static_cast<double>(k));
    EXPECT_DOUBLE_EQ(out.trajectory.poses[k].y, 0.0);
  }
}

TEST_F(ExploreGuidanceTest, RejectsACurvatureTooLargeForTheSpacing) {
  EXPECT_THROW(make("{plugin: explore, spacing: 1.0, max_curvature: 2.5}"), ConfigError);
}

}  // namespace
}  // namespace saferpath
