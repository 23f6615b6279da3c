// Known-answer tests of the minimal plugins, loaded from the build's plugin folder.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/plugin_factory.h"
#include "saferpath/config_validation.h"
#include "saferpath/guidance_source.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/refiner.h"
#include "saferpath/safety_supervisor.h"
#include "saferpath/tracker.h"
#include "saferpath/traversability_mapper.h"

namespace saferpath {
namespace {

class MinimalPlugins : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new PluginRegistry(Logger(LogLevel::kOff));
    registry_->load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
  }
  static void TearDownTestSuite() { delete registry_; }

  template <class T>
  std::unique_ptr<T> make(const std::string& yaml) {
    return test::make_plugin<T>(*registry_, robot_, yaml, 0);
  }

  static PluginRegistry* registry_;
  RobotDescription robot_;
};
PluginRegistry* MinimalPlugins::registry_ = nullptr;

TEST_F(MinimalPlugins, PdTrackerFollowsTheUpstreamFormula) {
  auto pd = make<Tracker>("{plugin: pd, lookahead: 1, dt: 0.25, max_v: 10, max_w: 10}");
  RobotState s;
  s.pose = {1.0, 1.0, M_PI / 2};
  // Reference in odom: the robot at (1,1) facing +y; the next pose 0.5 ahead and 0.1 to the right.
  Trajectory ref;
  ref.frame = Frame::kOdom;
  ref.poses = {{1.0, 1.0, M_PI / 2}, {1.1, 1.5, M_PI / 2}};
  const TrackerOutput out = pd->track(ref, s);
  EXPECT_NEAR(out.command.v, 0.5 / 0.25, 1e-12);
  EXPECT_NEAR(out.command.omega, std::atan(-0.1 / 0.5) / 0.25, 1e-12);

  auto clipped = make<Tracker>("pd");  // upstream limits 0.2 m/s, 0.4 rad/s
  const TrackerOutput c = clipped->track(ref, s);
  EXPECT_NEAR(c.command.v, 0.2, 1e-12);
  EXPECT_NEAR(c.command.omega, -0.4, 1e-12);

  // Target straight to the side: rotate in place at pi / (2 dt).
  ref.poses = {{1.0, 1.0, M_PI / 2}, {0.5, 1.0, M_PI}};
  const TrackerOutput side = pd->track(ref, s);
  EXPECT_DOUBLE_EQ(side.command.v, 0.0);
  EXPECT_NEAR(side.command.omega, M_PI / 0.5, 1e-12);
  // Target at the robot: turn by its heading.
  ref.poses = {{1.0, 1.0, M_PI / 2 + 0.1}};
  EXPECT_NEAR(pd->track(ref, s).command.omega, 0.1 / 0.25, 1e-9);
}

TEST_F(MinimalPlugins, FixedGuidanceInOdomFrameAdvancesAndReachesTheGoal) {
  auto g = make<GuidanceSource>("{plugin: fixed, frame: odom, waypoints: [[1, 0], [2, 0], [3, 0]], goal_tolerance: 0.1}");
  Observation obs;
  obs.state.pose = {0.0, 0.0, 0.0};
  Guidance out = g->propose(obs);
  ASSERT_EQ(out.trajectory.size(), 4u);
  EXPECT_EQ(out.trajectory.frame, Frame::kRobot);
  EXPECT_NEAR(out.trajectory.poses[1].x, 1.0, 1e-12);
  EXPECT_FALSE(out.goal_reached);
  // At (1.5, 0) facing +x: the nearest waypoint (1, 0) is behind and is skipped.
  obs.state.pose = {1.5, 0.0, 0.0};
  out = g->propose(obs);
  ASSERT_EQ(out.trajectory.size(), 3u);  // origin + (2,0) + (3,0)
  EXPECT_NEAR(out.trajectory.poses[1].x, 0.5, 1e-12);
  EXPECT_NEAR(out.trajectory.poses[2].x, 1.5, 1e-12);
  // Facing +y the same route lies to the right.
  obs.state.pose = {1.5, 0.0, M_PI / 2};
  out = g->propose(obs);
  EXPECT_NEAR(out.trajectory.poses.back().y, -1.5, 1e-12);
  obs.state.pose = {2.95, 0.0, 0.0};
  EXPECT_TRUE(g->propose(obs).goal_reached);
}

TEST_F(MinimalPlugins, FixedGuidanceInRobotFramePrependsTheOrigin) {
  auto g = make<GuidanceSource>("{plugin: fixed, waypoints: [[0.5, 0], [1, 0.5]], dt: 0.5}");
  Observation obs;
  obs.state.pose = {3, 4, 1};
  const Guidance out = g->propose(obs);
  ASSERT_EQ(out.trajectory.size(), 3u);
  EXPECT_DOUBLE_EQ(out.trajectory.poses[0].x, 0.0);
  EXPECT_DOUBLE_EQ(out.trajectory.dt, 0.5);
  EXPECT_NEAR(out.trajectory.poses[1].theta, std::atan2(0.5, 0.5), 1e-12);
}

TEST_F(MinimalPlugins, PassthroughRefinerChecksWaypointsAgainstTheThreshold) {
  auto r = make<Refiner>("{plugin: passthrough, threshold: -0.5}");
  const Trajectory t = Trajectory::from_points({{0, 0}, {1, 0}}, 0.5, Frame::kRobot);
  const RobotState s;
  const UniformScoreField free(-1.0), edge(-0.2);
  const Refinement ok = r->refine({t, free, s});
  EXPECT_TRUE(ok.feasible);
  EXPECT_EQ(ok.trajectory.size(), 2u);
  const Refinement bad = r->refine({t, edge, s});
  EXPECT_FALSE(bad.feasible);
  EXPECT_EQ(bad.evaluations, 2);
}

TEST_F(MinimalPlugins, NoneMapperIsUniformAndPassthroughSupervisorTracks) {
  auto m = make<TraversabilityMapper>("{plugin: none, value: -0.25}");
  const auto field = m->map(Observation{});
  EXPECT_DOUBLE_EQ(field->score({5, -3}), -0.25);
  auto s = make<SafetySupervisor>("passthrough");
  Refinement r;
  r.trajectory = Trajectory::from_points({{0, 0}, {1, 0}}, 0.5, Frame::kRobot);
  r.feasible = false;
  const Guidance g;
  const RobotState st;
  const Decision d = s->decide({r, g, *field, st});
  EXPECT_EQ(d.action, Decision::Action::kTrack);
  EXPECT_NE(d.reason.find("infeasible"), std::string::npos);
}

}  // namespace
}  // namespace saferpath
