// The `score_memory` mapper: which field answers a point (current, newest remembered, or the
// current field's policy), odometry alignment with known poses, the rotated gradient against
// finite differences, and what the plugin remembers and forgets.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "../support/plugin_factory.h"
#include "memory_score_field.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/traversability_mapper.h"

namespace saferpath::memory {
namespace {

// Observes the points of an axis-aligned window (its own frame) and scores them a x + b y + c;
// elsewhere +1 (out of view).
class WindowField final : public ScoreField {
 public:
  WindowField(Bounds2 window, double a, double b, double c) : window_(window), a_(a), b_(b), c_(c) {}
  void score(const Point2* p, std::size_t n, double* s) const override {
    for (std::size_t i = 0; i < n; ++i) s[i] = is_observed(p[i]) ? a_ * p[i].x + b_ * p[i].y + c_ : 1.0;
  }
  void score_with_gradient(const Point2* p, std::size_t n, double* s, Point2* g) const override {
    score(p, n, s);
    for (std::size_t i = 0; i < n; ++i) g[i] = is_observed(p[i]) ? Point2{a_, b_} : Point2{0.0, 0.0};
  }
  bool is_observed(Point2 p) const override { return window_.contains(p); }
  std::string describe() const override { return "window"; }

 private:
  Bounds2 window_;
  double a_, b_, c_;
};

// The current camera sees x in [1, 3] ahead; the past ones saw other parts of the floor.
std::shared_ptr<const ScoreField> ahead() { return std::make_shared<WindowField>(Bounds2{{1, -1}, {3, 1}}, 0, 0, -0.5); }

TEST(MemoryScoreField, CurrentDataWinsAndUnseenPointsKeepTheCurrentPolicy) {
  auto past = std::make_shared<WindowField>(Bounds2{{-10, -10}, {10, 10}}, 0, 0, 0.7);  // sees everything
  const MemoryScoreField f(ahead(), {}, {{past, {}}});
  EXPECT_DOUBLE_EQ(f.score({2.0, 0.0}), -0.5);  // in view now: the current field
  EXPECT_DOUBLE_EQ(f.score({0.2, 0.5}), 0.7);   // beside the robot: remembered
  EXPECT_EQ(f.source({2.0, 0.0}), -1);
  EXPECT_EQ(f.source({0.2, 0.5}), 0);
  const MemoryScoreField forgetful(ahead(), {}, {});
  EXPECT_DOUBLE_EQ(forgetful.score({0.2, 0.5}), 1.0);  // no memory: the out-of-view policy
  EXPECT_FALSE(forgetful.is_observed({0.2, 0.5}));
  EXPECT_TRUE(f.is_observed({0.2, 0.5}));
  EXPECT_DOUBLE_EQ(f.score({50.0, 0.0}), 1.0);  // nobody saw it
}

TEST(MemoryScoreField, RememberedPointsAreMovedByOdometry) {
  // Then: the robot at the odom origin facing +x saw the odom window x in [2, 4], y in [-1, 1],
  // scoring s = x (in its frame, = odom x). Now: the robot at (2, 0) facing +y (turned left).
  auto then = std::make_shared<WindowField>(Bounds2{{2, -1}, {4, 1}}, 1.0, 0.0, 0.0);
  const Pose2 now_pose{2.0, 0.0, M_PI / 2};
  const MemoryScoreField f(ahead(), now_pose, {{then, Pose2{0, 0, 0}}});
  // The current frame's point (0, -1) — one metre to the robot's right — is odom (3, 0).
  EXPECT_NEAR(f.score({0.0, -1.0}), 3.0, 1e-12);
  // (0.5, 0) — half a metre ahead, below the current view — is odom (2, 0.5).
  EXPECT_NEAR(f.score({0.5, 0.0}), 2.0, 1e-12);
  // Behind the robot, (-0.5, 0), is odom (2, -0.5): also seen then.
  EXPECT_NEAR(f.score({-0.5, 0.0}), 2.0, 1e-12);
}

TEST(MemoryScoreField, TheNewestRememberedFieldAnswersFirst) {
  auto newer = std::make_shared<WindowField>(Bounds2{{-1, -1}, {1, 1}}, 0, 0, 0.2);
  auto older = std::make_shared<WindowField>(Bounds2{{-5, -5}, {5, 5}}, 0, 0, 0.9);
  const MemoryScoreField f(ahead(), {}, {{newer, {}}, {nullptr, {}}, {older, {}}});
  EXPECT_DOUBLE_EQ(f.score({0.5, 0.5}), 0.2);
  EXPECT_DOUBLE_EQ(f.score({0.5, 3.0}), 0.9);  // only the older one saw it
  EXPECT_EQ(f.source({0.5, 3.0}), 1);          // the null entry is skipped
}

TEST(MemoryScoreField, GradientIsRotatedIntoTheCurrentFrame) {
  auto then = std::make_shared<WindowField>(Bounds2{{-10, -10}, {10, 10}}, 0.3, -0.8, 0.1);
  const Pose2 now_pose{1.0, 2.0, 0.7};
  const MemoryScoreField f(ahead(), now_pose, {{then, Pose2{-0.5, 0.4, -0.2}}});
  const Point2 points[] = {{0.3, 0.6}, {-0.4, -0.2}, {2.0, 0.0}};
  for (const Point2& p : points) {
    double s = 0.0;
    Point2 g;
    f.score_with_gradient(&p, 1, &s, &g);
    EXPECT_DOUBLE_EQ(s, f.score(p));
    const double h = 1e-6;
    const double gx = (f.score({p.x + h, p.y}) - f.score({p.x - h, p.y})) / (2 * h);
    const double gy = (f.score({p.x, p.y + h}) - f.score({p.x, p.y - h})) / (2 * h);
    EXPECT_NEAR(g.x, gx, 1e-7) << p.x << ", " << p.y;
    EXPECT_NEAR(g.y, gy, 1e-7) << p.x << ", " << p.y;
  }
}

// The plugin around the `none` mapper (one score, observed everywhere): what is checked here is
// what the plugin keeps, through its field's description.
class ScoreMemoryMapperTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new PluginRegistry(Logger(LogLevel::kOff));
    registry_->load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
  }
  static void TearDownTestSuite() { delete registry_; }
  std::unique_ptr<TraversabilityMapper> make(const std::string& extra) {
    return test::make_plugin<TraversabilityMapper>(*registry_, robot_, "{plugin: score_memory, mapper: none" + extra + "}", 1);
  }
  static std::string remembered(TraversabilityMapper& m, double time, Point2 where) {
    Observation o;
    o.time = time;
    o.state.pose = {where.x, where.y, 0.0};
    return m.map(o)->describe();
  }
  static PluginRegistry* registry_;
  RobotDescription robot_;
};
PluginRegistry* ScoreMemoryMapperTest::registry_ = nullptr;

TEST_F(ScoreMemoryMapperTest, KeepsAtMostFramesAndForgetsOldFarAndOnReset) {
  auto m = make(", frames: 2, max_age: 1.5, max_travel: 1.0");
  EXPECT_NE(remembered(*m, 0.0, {0, 0}).find("memory of 0 frames"), std::string::npos);
  EXPECT_NE(remembered(*m, 0.5, {0.1, 0}).find("memory of 1 frame"), std::string::npos);
  EXPECT_NE(remembered(*m, 1.0, {0.2, 0}).find("memory of 2 frames"), std::string::npos);
  EXPECT_NE(remembered(*m, 1.5, {0.3, 0}).find("memory of 2 frames"), std::string::npos);  // capped
  // The frames kept are those of 1.5 (1.1 s old: kept) and 1.0 (1.6 s old: forgotten).
  EXPECT_NE(remembered(*m, 2.6, {0.4, 0}).find("memory of 1 frame"), std::string::npos);
  EXPECT_NE(remembered(*m, 5.0, {0.5, 0}).find("memory of 0 frames"), std::string::npos);  // all too old
  EXPECT_NE(remembered(*m, 5.5, {2.0, 0}).find("memory of 0 frames"), std::string::npos);  // 1.5 m away
  EXPECT_NE(remembered(*m, 6.0, {2.1, 0}).find("memory of 1 frame"), std::string::npos);
  EXPECT_NE(remembered(*m, 1.0, {2.1, 0}).find("memory of 0 frames"), std::string::npos);  // time went back
  m->reset();
  EXPECT_NE(remembered(*m, 7.0, {2.1, 0}).find("memory of 0 frames"), std::string::npos);
}

}  // namespace
}  // namespace saferpath::memory
