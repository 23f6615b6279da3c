#include <gtest/gtest.h>

#include <cmath>

#include "../support/plugin_factory.h"
#include "analytic_fields.h"
#include "saferpath/config_validation.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/safety_supervisor.h"

namespace saferpath {
namespace {

class Emergency : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new PluginRegistry(Logger(LogLevel::kOff));
    registry_->load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
  }
  static void TearDownTestSuite() { delete registry_; }

  std::unique_ptr<SafetySupervisor> make(const std::string& yaml) {
    return test::make_plugin<SafetySupervisor>(*registry_, robot_, yaml, 0);
  }

  // A refinement whose end point marks which frame it came from.
  static Refinement refinement(bool feasible, double tag) {
    Refinement r;
    r.feasible = feasible;
    r.trajectory = Trajectory::from_points({{0, 0}, {0.5, 0}, {1.0, tag}}, 0.5, Frame::kRobot);
    return r;
  }

  Decision step(SafetySupervisor& s, const Refinement& r, const ScoreField& f, double heading = 0.0) {
    state_.pose.theta = heading;
    return s.decide({r, guidance_, f, state_});
  }

  static PluginRegistry* registry_;
  RobotDescription robot_;
  RobotState state_;
  Guidance guidance_;
};
PluginRegistry* Emergency::registry_ = nullptr;

TEST_F(Emergency, TracksFeasibleRefinements) {
  auto s = make("emergency_indicator");
  const UniformScoreField free(-1);
  const Decision d = step(*s, refinement(true, 0.1), free);
  EXPECT_EQ(d.action, Decision::Action::kTrack);
  EXPECT_DOUBLE_EQ(d.trajectory.poses.back().y, 0.1);
  EXPECT_FALSE(d.emergency);
}

TEST_F(Emergency, ReChecksAFeasibleClaimTheRefinerDidNotVerify) {
  // Every point scores 0 here. A verified feasible refinement is trusted as is; the same
  // trajectory with an unchecked claim against delta = -0.05 fails the supervisor's tube check
  // (0 > -0.05), and passes against delta = 0.05.
  const UniformScoreField field(0.0);
  Refinement verified = refinement(true, 0.0);
  auto trusting = make("emergency_indicator");
  EXPECT_EQ(step(*trusting, verified, field).action, Decision::Action::kTrack);

  Refinement claimed = refinement(true, 0.0);
  claimed.unchecked_claim = FeasibilityCheck{-0.05, 0.3, 1};
  auto strict = make("emergency_indicator");
  const Decision refused = step(*strict, claimed, field);
  EXPECT_EQ(refused.action, Decision::Action::kRotate);
  EXPECT_NE(refused.reason.find("supervisor's tube check"), std::string::npos) << refused.reason;

  claimed.unchecked_claim = FeasibilityCheck{0.05, 0.3, 1};
  auto passing = make("emergency_indicator");
  EXPECT_EQ(step(*passing, claimed, field).action, Decision::Action::kTrack);
}

TEST_F(Emergency, TurnsTowardTheFreerSide) {
  const test::HalfPlaneField right_blocked(0.1, 0.3, 1.0);   // obstacle where y < 0.1
  const test::HalfPlaneField left_blocked(-0.1, 0.3, -1.0);  // obstacle where y > -0.1
  auto a = make("emergency_indicator");
  const Decision left = step(*a, refinement(false, 0), right_blocked);
  EXPECT_EQ(left.action, Decision::Action::kRotate);
  EXPECT_NEAR(left.omega, M_PI / 4, 1e-12);
  EXPECT_TRUE(left.emergency);
  EXPECT_NE(left.reason.find("rotating left"), std::string::npos) << left.reason;
  auto b = make("{plugin: emergency_indicator, rotation_rate: 0.5}");
  EXPECT_NEAR(step(*b, refinement(false, 0), left_blocked).omega, -0.5, 1e-12);
}

TEST_F(Emergency, TiesFollowTheTieBreak) {
  const UniformScoreField blocked(1.0);
  auto cw = make("emergency_indicator");
  EXPECT_LT(step(*cw, refinement(false, 0), blocked).omega, 0.0);
  auto ccw = make("{plugin: emergency_indicator, tie_break: counterclockwise}");
  EXPECT_GT(step(*ccw, refinement(false, 0), blocked).omega, 0.0);
}

TEST_F(Emergency, ReleasesOnlyAfterConsecutiveFeasibleAndNeverReusesStaleData) {
  const test::HalfPlaneField right_blocked(0.1, 0.3);
  auto s = make("{plugin: emergency_indicator, release_after: 2}");
  EXPECT_EQ(step(*s, refinement(false, 1.0), right_blocked, 0.0).action, Decision::Action::kRotate);
  const Decision confirm = step(*s, refinement(true, 2.0), UniformScoreField(1.0), 0.2);
  EXPECT_EQ(confirm.action, Decision::Action::kStop);  // 1 of 2: hold this heading to confirm
  EXPECT_TRUE(confirm.emergency);
  EXPECT_NE(confirm.reason.find("confirming"), std::string::npos);
  const Decision resumed = step(*s, refinement(false, 3.0), right_blocked, 0.2);  // streak reset
  EXPECT_EQ(resumed.action, Decision::Action::kRotate);
  EXPECT_GT(resumed.omega, 0.0);  // the same direction as before
  EXPECT_EQ(step(*s, refinement(true, 4.0), right_blocked, 0.4).action, Decision::Action::kStop);  // 1 of 2
  const Decision released = step(*s, refinement(true, 5.0), right_blocked, 0.8);                      // 2 of 2
  ASSERT_EQ(released.action, Decision::Action::kTrack);
  EXPECT_DOUBLE_EQ(released.trajectory.poses.back().y, 5.0);  // this frame's trajectory, nothing older
}

TEST_F(Emergency, ReportsStuckAfterTheMaximumRotation) {
  const UniformScoreField blocked(1.0);
  auto s = make("{plugin: emergency_indicator, max_rotation: 1.0}");
  double heading = 0.0;
  Decision d = step(*s, refinement(false, 0), blocked, heading);
  for (int i = 0; i < 3; ++i) {
    heading -= 0.3;  // turning right, 0.3 rad per frame: 0.9 rad after three frames
    d = step(*s, refinement(false, 0), blocked, heading);
    EXPECT_EQ(d.action, Decision::Action::kRotate) << i;
  }
  heading -= 0.3;  // 1.2 rad
  d = step(*s, refinement(false, 0), blocked, heading);
  EXPECT_EQ(d.action, Decision::Action::kStop);
  EXPECT_TRUE(d.emergency);
  EXPECT_NE(d.reason.find("stuck"), std::string::npos);
  // Rotation is measured across the +-pi wrap too.
  auto w = make("{plugin: emergency_indicator, max_rotation: 0.5}");
  step(*w, refinement(false, 0), blocked, M_PI - 0.2);
  EXPECT_EQ(step(*w, refinement(false, 0), blocked, -M_PI + 0.2).action, Decision::Action::kRotate);  // 0.4 rad
  EXPECT_EQ(step(*w, refinement(false, 0), blocked, -M_PI + 0.4).action, Decision::Action::kStop);    // 0.6 rad
}

TEST_F(Emergency, SweepsBothSidesOfTheStartHeadingBeforeTurningFurther) {
  // The right half is blocked, so the rotation starts left. With sweep_limit 0.5 rad it turns
  // back at +0.6 (the first frame past the limit), passes the start heading, and goes on turning
  // right once past -0.5; a feasible refinement anywhere releases as usual.
  const test::HalfPlaneField right_blocked(0.1, 0.3, 1.0);
  const UniformScoreField blocked(1.0);
  auto s = make("{plugin: emergency_indicator, sweep_limit: 0.5}");
  EXPECT_GT(step(*s, refinement(false, 0), right_blocked, 0.0).omega, 0.0);
  EXPECT_GT(step(*s, refinement(false, 0), blocked, 0.3).omega, 0.0);
  const double back_at[] = {0.6, 0.3, 0.0, -0.3, -0.6, -0.9, -1.2};
  for (double heading : back_at) EXPECT_LT(step(*s, refinement(false, 0), blocked, heading).omega, 0.0) << heading;
  const Decision released = step(*s, refinement(true, 7.0), blocked, -1.5);
  ASSERT_EQ(released.action, Decision::Action::kTrack);
  EXPECT_DOUBLE_EQ(released.trajectory.poses.back().y, 7.0);
  // A new activation sweeps again from its own start heading (-1.5): right first this time.
  const test::HalfPlaneField left_blocked(-0.1, 0.3, -1.0);
  EXPECT_LT(step(*s, refinement(false, 0), left_blocked, -1.5).omega, 0.0);
  EXPECT_LT(step(*s, refinement(false, 0), blocked, -1.8).omega, 0.0);
  EXPECT_GT(step(*s, refinement(false, 0), blocked, -2.1).omega, 0.0);  // 0.6 past its start: back
  // Without a sweep (the default, the paper's rule) the rotation keeps its direction.
  auto paper = make("emergency_indicator");
  step(*paper, refinement(false, 0), right_blocked, 0.0);
  for (double heading : {0.4, 0.8, 1.2, 1.6, 2.0, 2.4}) EXPECT_GT(step(*paper, refinement(false, 0), blocked, heading).omega, 0.0);
  // The sweep counts toward max_rotation: 0.6 rad out, 0.6 back to the start, 0.6 past it is 1.8.
  auto bounded = make("{plugin: emergency_indicator, sweep_limit: 0.5, max_rotation: 2.0}");
  step(*bounded, refinement(false, 0), right_blocked, 0.0);
  for (double heading : {0.3, 0.6, 0.3, 0.0, -0.3}) step(*bounded, refinement(false, 0), blocked, heading);
  EXPECT_EQ(step(*bounded, refinement(false, 0), blocked, -0.6).action, Decision::Action::kRotate);  // 1.8 rad
  EXPECT_EQ(step(*bounded, refinement(false, 0), blocked, -0.9).action, Decision::Action::kStop);    // 2.1 rad: stuck
}

TEST_F(Emergency, ResetForgetsTheRotation) {
  auto s = make("emergency_indicator");
  step(*s, refinement(false, 0), UniformScoreField(1.0));
  s->reset();
  EXPECT_EQ(step(*s, refinement(true, 0), UniformScoreField(-1.0)).action, Decision::Action::kTrack);
}

}  // namespace
}  // namespace saferpath
