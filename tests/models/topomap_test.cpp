// Topological-map localisation and subgoal choice (upstream rules, docs/official-code.md §A.3 / §G.7) on a
// scripted distance model, and the topomap folder's error cases.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "odometry_localisation.h"
#include "topological_map.h"
#include "topomap_navigator.h"

namespace saferpath::models {
namespace {

// Distances from a script: distance(node) for the frame being processed; records windows.
class ScriptedDistances final : public NodeDistanceModel {
 public:
  std::function<double(std::size_t)> distance;
  std::vector<std::pair<std::size_t, std::size_t>> windows;

  std::vector<double> distances(std::size_t first, std::size_t last) override {
    windows.emplace_back(first, last);
    std::vector<double> out;
    for (std::size_t i = first; i <= last; ++i) out.push_back(distance(i));
    return out;
  }
};

// The robot stands at `position` along the route: distance |node - position| steps (+ offset).
std::function<double(std::size_t)> at(double position, double offset = 0.0) {
  return [=](std::size_t node) { return std::abs(static_cast<double>(node) - position) + offset; };
}

TEST(TopomapNavigator, WindowIsAroundTheClosestNodeAndStopsAtTheGoal) {
  TopomapNavigator nav(20, {4, 3.0, -1, -1.0}, SubgoalRule::kNomad);
  EXPECT_EQ(nav.goal_node(), 19u);
  ScriptedDistances model;
  model.distance = at(10.0);  // far from the start: nearest in [0, 5] is node 5
  TopomapStep s = nav.step(model);
  EXPECT_EQ(model.windows.back(), std::make_pair(std::size_t{0}, std::size_t{5}));  // [max(0-4,0), min(0+5,19)]
  EXPECT_EQ(s.closest, 5u);
  s = nav.step(model);
  EXPECT_EQ(model.windows.back(), std::make_pair(std::size_t{1}, std::size_t{10}));  // 2r + 2 = 10 candidates
  EXPECT_EQ(s.closest, 10u);
  model.distance = at(19.0);
  nav.step(model);
  nav.step(model);
  s = nav.step(model);
  EXPECT_EQ(model.windows.back().second, 19u);  // never past the goal node
  EXPECT_EQ(s.closest, 19u);
  EXPECT_TRUE(s.goal_reached);
}

TEST(TopomapNavigator, AGoalThresholdWaitsForTheGoalNodeItself) {
  // Nodes 2.4 steps apart (0.5 m at 0.21 m per step), goal node 9 at 21.6 steps. The robot walks
  // forward in half steps. Upstream: the goal counts as reached once the node before it is
  // within the close threshold (the closest node becomes the goal), about 3 steps early. With
  // goal_threshold 1, once the goal node itself is within 1 step.
  const double spacing = 2.4, goal = 9 * spacing;
  double first_reached[2] = {-1.0, -1.0};
  for (int variant = 0; variant < 2; ++variant) {
    TopomapSettings settings{4, 3.0, -1, -1.0};
    settings.goal_threshold = variant == 0 ? -1.0 : 1.0;
    TopomapNavigator nav(10, settings, SubgoalRule::kGnmVint);
    ScriptedDistances model;
    for (double p = 0.0; p <= goal + 1e-9; p += 0.5) {
      model.distance = [=](std::size_t node) { return std::abs(spacing * static_cast<double>(node) - p); };
      if (nav.step(model).goal_reached) {
        first_reached[variant] = p;
        break;
      }
    }
  }
  EXPECT_GE(first_reached[0], 0.0);
  EXPECT_LT(first_reached[0], goal - 2.5);
  EXPECT_GE(first_reached[1], goal - 1.0 - 1e-9);
  EXPECT_LE(first_reached[1], goal - 0.5 + 1e-9);
}

TEST(TopomapNavigator, NomadAdvancesTheSubgoalWhenCloseAndStaysOtherwise) {
  TopomapNavigator nav(6, {4, 3.0, -1, -1.0}, SubgoalRule::kNomad);
  ScriptedDistances model;
  // Far from everything (nearest node 0 at 5 steps): subgoal = the nearest node itself.
  model.distance = at(0.0, 5.0);
  TopomapStep s = nav.step(model);
  EXPECT_EQ(s.nearest, 0u);
  EXPECT_EQ(s.subgoal, 0u);
  EXPECT_EQ(s.closest, 0u);
  EXPECT_FALSE(s.goal_reached);
  // Close to node 2 (d = 1 < 3): closest 2, subgoal 3.
  model.distance = at(2.0, 1.0);
  s = nav.step(model);
  EXPECT_EQ(s.closest, 2u);
  EXPECT_EQ(s.subgoal, 3u);
  // d_min exactly at the threshold is not close for NoMaD (strict <).
  model.distance = at(3.0, 3.0);
  s = nav.step(model);
  EXPECT_EQ(s.closest, 3u);
  EXPECT_EQ(s.subgoal, 3u);
  // At the last node the subgoal cannot advance past the window's end; the goal is reached.
  model.distance = at(5.0);
  s = nav.step(model);
  EXPECT_EQ(s.closest, 5u);
  EXPECT_EQ(s.subgoal, 5u);
  EXPECT_TRUE(s.goal_reached);
}

TEST(TopomapNavigator, GnmVintAdvancesTheClosestNodeWhenClose) {
  TopomapNavigator nav(6, {4, 3.0, -1, -1.0}, SubgoalRule::kGnmVint);
  ScriptedDistances model;
  model.distance = at(0.0, 4.0);  // d_min = 4 > 3: stay, predict toward node 0
  TopomapStep s = nav.step(model);
  EXPECT_EQ(s.subgoal, 0u);
  EXPECT_EQ(s.closest, 0u);
  model.distance = at(1.0, 3.0);  // d_min = 3: not > 3, so close: aim at 2, closest becomes 2
  s = nav.step(model);
  EXPECT_EQ(s.nearest, 1u);
  EXPECT_EQ(s.subgoal, 2u);
  EXPECT_EQ(s.closest, 2u);
  model.distance = at(4.0);  // close to 4: closest 5 = goal
  s = nav.step(model);
  EXPECT_EQ(s.subgoal, 5u);
  EXPECT_EQ(s.closest, 5u);
  EXPECT_TRUE(s.goal_reached);
}

TEST(TopomapNavigator, ExplicitGoalNodeBoundsTheWindowAndResetReturnsToNodeZero) {
  TopomapNavigator nav(10, {2, 3.0, 4, -1.0}, SubgoalRule::kNomad);
  ScriptedDistances model;
  model.distance = at(9.0);  // the robot looks like node 9, but the goal is node 4
  TopomapStep s = nav.step(model);
  EXPECT_EQ(s.last, 3u);  // min(0 + 2 + 1, 4)
  s = nav.step(model);
  EXPECT_EQ(s.last, 4u);
  EXPECT_EQ(s.closest, 4u);
  EXPECT_TRUE(s.goal_reached);
  nav.reset();
  EXPECT_EQ(nav.closest_node(), 0u);
  EXPECT_THROW(TopomapNavigator(10, {2, 3.0, 10, -1.0}, SubgoalRule::kNomad), std::invalid_argument);
  EXPECT_THROW(TopomapNavigator(10, {2, 3.0, -2}, SubgoalRule::kNomad), std::invalid_argument);
  EXPECT_THROW(TopomapNavigator(0, {}, SubgoalRule::kNomad), std::invalid_argument);
}

TEST(TopomapNavigator, FirstMinimumWinsAndBadModelOutputIsRefused) {
  TopomapNavigator nav(5, {4, 0.5, -1, -1.0}, SubgoalRule::kNomad);
  ScriptedDistances model;
  model.distance = [](std::size_t node) { return node == 1 || node == 3 ? 1.0 : 9.0; };
  EXPECT_EQ(nav.step(model).nearest, 1u);  // numpy argmin: the first
  model.distance = [](std::size_t) { return NAN; };
  EXPECT_THROW(nav.step(model), std::runtime_error);
  EXPECT_EQ(nav.closest_node(), 1u);  // unchanged
}

// --- The topomap folder --------------------------------------------------------------------

// A straight route along x: nodes every 0.5 m from 0 to 5 m (11 nodes), recorded facing +x.
std::vector<Pose2> straight_route() {
  std::vector<Pose2> nodes;
  for (int i = 0; i <= 10; ++i) nodes.push_back({0.5 * i, 0.0, 0.0});
  return nodes;
}

OdometryNavigatorSettings odometry_settings(std::size_t radius, double lookahead, double goal_distance) {
  OdometryNavigatorSettings o;
  o.radius = radius;
  o.goal_node = -1;
  o.lookahead = lookahead;
  o.goal_distance = goal_distance;
  o.metres_per_step = 0.25;
  return o;
}

TEST(OdometryNavigator, TheOdometryIsTiedToNodeZeroByTheAnchor) {
  OdometryNavigator nav(straight_route(), odometry_settings(4, 1.0, 0.2));
  // The robot's odometry frame is not the map's: it stands at node 0 at odom pose (2, 3, pi/2).
  nav.anchor({2.0, 3.0, M_PI / 2});
  // 1.2 m forward along its heading: map position (1.2, 0), on segment (2, 3) at t = 0.4.
  const TopomapStep s = nav.step({2.0, 4.2, M_PI / 2});
  EXPECT_NEAR(nav.position_in_map().x, 1.2, 1e-12);
  EXPECT_NEAR(nav.position_in_map().y, 0.0, 1e-12);
  EXPECT_NEAR(nav.progress(), 1.2, 1e-12);
  EXPECT_EQ(s.closest, 2u);
  EXPECT_EQ(s.subgoal, 5u);  // the first node at >= 1.2 + 1.0 m of route: 2.5 m
  EXPECT_EQ(s.first, 0u);
  EXPECT_EQ(s.last, 5u);  // [0 - 4, 0 + 4 + 1]: the window the visual mode would search
  ASSERT_EQ(s.distances.size(), 6u);
  EXPECT_NEAR(s.distances[0], 1.2 / 0.25, 1e-12);  // metres / metres_per_step
  EXPECT_NEAR(s.distances[5], 1.3 / 0.25, 1e-12);
  EXPECT_FALSE(s.goal_reached);
}

TEST(OdometryNavigator, BesideTheRouteTheSubgoalIsAheadNeverBehind) {
  OdometryNavigator nav(straight_route(), odometry_settings(10, 1.0, 0.2));
  nav.anchor({0.0, 0.0, 0.0});
  // An avoidance: 0.6 m beside the route, turned away. The nearest node (2.0 m) is behind the
  // robot's progress of 2.05 m; the subgoal is the first node 1 m of route further on.
  const TopomapStep s = nav.step({2.05, 0.6, 1.4});
  EXPECT_NEAR(nav.progress(), 2.05, 1e-12);
  EXPECT_EQ(s.closest, 4u);
  EXPECT_EQ(s.subgoal, 7u);  // 3.5 m >= 3.05 m
  // Walking along, the subgoal advances with the progress and stays lookahead metres ahead.
  for (double x = 0.0; x <= 4.0; x += 0.1) {
    const TopomapStep t = nav.step({x, -0.3, 0.0});
    EXPECT_GE(0.5 * static_cast<double>(t.subgoal), std::min(x + 1.0, 5.0) - 1e-9) << x;
    EXPECT_LT(0.5 * static_cast<double>(t.subgoal), x + 1.5 + 1e-9) << x;
  }
}

TEST(OdometryNavigator, TheGoalIsReachedWithinTheGoalDistanceOrWhenTheGoalNodeIsClosest) {
  OdometryNavigator within(straight_route(), odometry_settings(20, 1.0, 0.2));
  within.anchor({0.0, 0.0, 0.0});
  EXPECT_FALSE(within.step({4.75, 0.0, 0.0}).goal_reached);  // 0.25 m from the goal node
  const TopomapStep s = within.step({4.85, 0.1, 0.0});         // 0.18 m
  EXPECT_TRUE(s.goal_reached);
  EXPECT_EQ(s.subgoal, 10u);  // past the last lookahead: the goal node
  OdometryNavigator closest(straight_route(), odometry_settings(20, 1.0, -1.0));
  closest.anchor({0.0, 0.0, 0.0});
  EXPECT_FALSE(closest.step({4.7, 0.0, 0.0}).goal_reached);  // nearest in progress: node 9
  EXPECT_TRUE(closest.step({4.8, 0.0, 0.0}).goal_reached);   // node 10
}

TEST(OdometryNavigator, TheSearchStaysWithinRadiusOfTheClosestNodeAndResetStartsAgain) {
  OdometryNavigator nav(straight_route(), odometry_settings(1, 0.5, 0.2));
  nav.anchor({0.0, 0.0, 0.0});
  // A jump to 4.8 m: only the segments (0, 1) and (1, 2) are searched, so progress is 1.0 m.
  TopomapStep s = nav.step({4.8, 0.0, 0.0});
  EXPECT_EQ(s.last, 2u);
  EXPECT_NEAR(nav.progress(), 1.0, 1e-12);
  EXPECT_EQ(s.closest, 2u);
  s = nav.step({4.8, 0.0, 0.0});  // the window follows: segments 1 ... 3
  EXPECT_EQ(s.first, 1u);
  EXPECT_NEAR(nav.progress(), 2.0, 1e-12);
  nav.reset();
  EXPECT_FALSE(nav.anchored());
  EXPECT_THROW(nav.step({0.0, 0.0, 0.0}), std::logic_error);
  nav.anchor({0.0, 0.0, 0.0});
  EXPECT_EQ(nav.step({0.1, 0.0, 0.0}).first, 0u);
}

TEST(OdometryNavigator, BadInputIsRefused) {
  EXPECT_THROW(OdometryNavigator({}, odometry_settings(4, 1.0, 0.2)), std::invalid_argument);
  EXPECT_THROW(OdometryNavigator({{0.0, NAN, 0.0}}, odometry_settings(4, 1.0, 0.2)), std::invalid_argument);
  EXPECT_THROW(OdometryNavigator(straight_route(), odometry_settings(4, -1.0, 0.2)), std::invalid_argument);
  OdometryNavigatorSettings bad_goal = odometry_settings(4, 1.0, 0.2);
  bad_goal.goal_node = 11;
  EXPECT_THROW(OdometryNavigator(straight_route(), bad_goal), std::invalid_argument);
  OdometryNavigator nav(straight_route(), odometry_settings(4, 1.0, 0.2));
  EXPECT_THROW(nav.step({0.0, 0.0, 0.0}), std::logic_error);  // not anchored
  EXPECT_THROW(nav.anchor({INFINITY, 0.0, 0.0}), std::invalid_argument);
  nav.anchor({0.0, 0.0, 0.0});
  EXPECT_THROW(nav.step({NAN, 0.0, 0.0}), std::invalid_argument);
  // An explicit goal node ends the route there.
  OdometryNavigatorSettings early = odometry_settings(20, 1.0, 0.2);
  early.goal_node = 4;
  OdometryNavigator short_route(straight_route(), early);
  short_route.anchor({0.0, 0.0, 0.0});
  const TopomapStep s = short_route.step({1.9, 0.0, 0.0});
  EXPECT_EQ(s.last, 4u);
  EXPECT_EQ(s.subgoal, 4u);
  EXPECT_TRUE(s.goal_reached);
}

class TopomapFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("saferpath_topomap_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // An image whose red channel (RGB) is `value`.
  void image(const std::string& name, int value) {
    cv::Mat bgr(8, 8, CV_8UC3, cv::Scalar(0, 0, value));
    ASSERT_TRUE(cv::imwrite((dir_ / name).string(), bgr));
  }
  std::string error() {
    try {
      TopologicalMap map(dir_.string());
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "no error";
  }

  std::filesystem::path dir_;
};

TEST_F(TopomapFolder, NodesAreSortedByTheirNumberAndReadAsRgb) {
  for (int i : {10, 2, 0, 1, 9, 3, 4, 5, 6, 7, 8}) image(std::to_string(i) + ".png", 20 * i);
  std::ofstream(dir_ / "notes.txt") << "not an image";
  const TopologicalMap map(dir_.string());
  ASSERT_EQ(map.size(), 11u);
  for (std::size_t i = 0; i < map.size(); ++i) EXPECT_EQ(map.node(i).at<cv::Vec3b>(0, 0)[0], 20 * i) << i;  // R first
}

TEST_F(TopomapFolder, ErrorsNameTheFolderAndTheProblem) {
  EXPECT_NE(error().find("is empty: no node images"), std::string::npos) << error();
  image("0.png", 1);
  image("2.png", 1);
  EXPECT_NE(error().find("node 1 is missing"), std::string::npos) << error();
  EXPECT_NE(error().find(dir_.string()), std::string::npos);
  image("1.png", 1);
  image("1.jpg", 1);
  EXPECT_NE(error().find("node 1 has two images"), std::string::npos) << error();
  std::filesystem::remove(dir_ / "1.jpg");
  image("start.png", 1);
  EXPECT_NE(error().find("'start.png' is not named by its node number"), std::string::npos) << error();
  std::filesystem::remove(dir_ / "start.png");
  std::ofstream(dir_ / "1.png", std::ios::trunc) << "garbage";
  EXPECT_NE(error().find("cannot read image"), std::string::npos) << error();
  EXPECT_THROW(TopologicalMap((dir_ / "missing").string()), std::runtime_error);
  try {
    TopologicalMap((dir_ / "missing").string());
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("topomap folder not found: "), std::string::npos);
  }
}

TEST_F(TopomapFolder, RecordedNodePosesAreReadFromOdomCsv) {
  for (int i = 0; i < 3; ++i) image(std::to_string(i) + ".png", i);
  EXPECT_TRUE(TopologicalMap(dir_.string()).poses().empty());  // no odom.csv: no poses
  std::ofstream(dir_ / "odom.csv") << "node,time,x,y,theta\n0,0,0,0,0\n1,2.5,0.5,0.25,0.1\n2,5,1,0.5,-0.2\n";
  const TopologicalMap map(dir_.string());
  ASSERT_EQ(map.poses().size(), 3u);
  EXPECT_DOUBLE_EQ(map.poses()[1].x, 0.5);
  EXPECT_DOUBLE_EQ(map.poses()[1].y, 0.25);
  EXPECT_DOUBLE_EQ(map.poses()[2].theta, -0.2);
  const std::string file = (dir_ / "odom.csv").string();
  std::ofstream(file, std::ios::trunc) << "x,y\n";
  EXPECT_NE(error().find(file + ":1: the header must be 'node,time,x,y,theta'"), std::string::npos) << error();
  std::ofstream(file, std::ios::trunc) << "node,time,x,y,theta\n0,0,0,0,0\n1,2.5,zero,0,0\n";
  EXPECT_NE(error().find(file + ":3: 'zero' is not a finite number"), std::string::npos) << error();
  std::ofstream(file, std::ios::trunc) << "node,time,x,y,theta\n0,0,0,0,0\n2,2.5,0,0,0\n";
  EXPECT_NE(error().find(file + ":3: node '2' out of order: expected node 1"), std::string::npos) << error();
  std::ofstream(file, std::ios::trunc) << "node,time,x,y,theta\n0,0,0,0,0\n1,2.5,0,0\n";
  EXPECT_NE(error().find(file + ":3: expected 5 values"), std::string::npos) << error();
  std::ofstream(file, std::ios::trunc) << "node,time,x,y,theta\n0,0,0,0,0\n1,2.5,0,0,0\n";
  EXPECT_NE(error().find("has poses of 2 nodes, the folder has 3 node images"), std::string::npos) << error();
}

}  // namespace
}  // namespace saferpath::models
