// The closest approach of a trial's path to its goal, and the near-miss table built on it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "saferpath/experiment/goal_approach.h"
#include "saferpath/experiment/summary.h"

namespace saferpath::experiment {
namespace {

TEST(ClosestApproach, IsTheDistanceToThePolylineNotToItsVertices) {
  // Passing the goal (5, 0) 0.4 m to its left between two frames 10 m apart: the vertices are
  // 5.02 m away, the segment 0.4 m.
  EXPECT_NEAR(closest_approach({{0.0, 0.4}, {10.0, 0.4}}, {5.0, 0.0}), 0.4, 1e-12);
  // Beyond a segment's end the end point is nearest: (3, 4) from the origin is 5 m.
  EXPECT_NEAR(closest_approach({{-2.0, 0.0}, {0.0, 0.0}}, {3.0, 4.0}), 5.0, 1e-12);
  // The nearest of several segments; a repeated position (a stop) is a zero-length segment.
  EXPECT_NEAR(closest_approach({{0.0, 0.0}, {0.0, 0.0}, {2.0, 2.0}, {4.0, 0.0}}, {2.0, 0.0}), std::sqrt(2.0), 1e-12);
  // One position is a point; none is infinitely far.
  EXPECT_NEAR(closest_approach({{1.0, 1.0}}, {4.0, 5.0}), 5.0, 1e-12);
  EXPECT_EQ(closest_approach({}, {0.0, 0.0}), std::numeric_limits<double>::infinity());
}

TrialRecord record(int trial, bool success, std::vector<Point2> path) {
  TrialRecord r;
  r.method = "m";
  r.trial = trial;
  r.success = success;
  r.outcome = success ? "success" : "stuck";
  r.final_pose = {path.back().x, path.back().y, 0.0};
  r.path = std::move(path);
  return r;
}

ExperimentSpec goal_spec() {
  ExperimentSpec spec;
  spec.name = "near";
  spec.has_goal = true;
  spec.goal = {10.0, 0.0};
  spec.goal_tolerance = 0.3;
  MethodSpec m;
  m.name = "m";
  m.label = "Method M";
  spec.methods.push_back(m);
  return spec;
}

TEST(NearMisses, CountTheFailuresWithinTwiceTheGoalTolerance) {
  const ExperimentSpec spec = goal_spec();
  EXPECT_DOUBLE_EQ(near_miss_radius(spec), 0.6);
  const std::vector<TrialRecord> records{
      record(0, true, {{0.0, 0.0}, {9.8, 0.0}}),                // success: not counted
      record(1, false, {{0.0, 0.0}, {9.0, 0.45}, {11.0, 0.45}}),  // passed the goal 0.45 m to its left
      record(2, false, {{0.0, 0.0}, {7.0, 0.0}}),                 // stopped 3 m short
      record(3, false, {{0.0, 0.0}, {9.0, -0.6}, {10.0, -0.6}}),  // stopped exactly at the radius: a near miss
  };
  const std::vector<MethodSummary> s = summarize(spec, records, {});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].failed, 3);
  EXPECT_EQ(s[0].near_misses, 2);
  EXPECT_NEAR(s[0].failed_closest_median, 0.6, 1e-12);
  EXPECT_NEAR(s[0].failed_closest_min, 0.45, 1e-12);
  EXPECT_NEAR(s[0].failed_closest_max, 3.0, 1e-12);
  const std::string md = summary_markdown(spec, s);
  EXPECT_NE(md.find("a near miss came within 0.60 m"), std::string::npos) << md;
  EXPECT_NE(md.find("| Method M | 3 | 0.60 [0.45, 3.00] | 2 |"), std::string::npos) << md;
  // The trials table gives each trial's closest approach, the success's too.
  const std::string csv = trials_csv(spec, records);
  EXPECT_NE(csv.find(",0.2\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",0.45\n"), std::string::npos) << csv;
}

TEST(NearMisses, AreNotReportedWhenSuccessIsLeavingARegion) {
  ExperimentSpec spec = goal_spec();
  spec.success = SuccessRule::kLeaveRegion;
  const std::vector<TrialRecord> records{record(0, false, {{0.0, 0.0}, {9.9, 0.0}})};
  const std::vector<MethodSummary> s = summarize(spec, records, {});
  EXPECT_EQ(s[0].failed, 0);
  EXPECT_EQ(summary_markdown(spec, s).find("near miss"), std::string::npos);
  const std::string csv = trials_csv(spec, records);
  EXPECT_EQ(csv.substr(csv.size() - 2), ",\n") << csv;  // the column is there, empty
}

TEST(NearMisses, NoTableWhenEveryTrialSucceeded) {
  const ExperimentSpec spec = goal_spec();
  const std::vector<MethodSummary> s = summarize(spec, {record(0, true, {{0.0, 0.0}, {10.0, 0.1}})}, {});
  EXPECT_EQ(s[0].failed, 0);
  EXPECT_EQ(summary_markdown(spec, s).find("near miss"), std::string::npos);
}

}  // namespace
}  // namespace saferpath::experiment
