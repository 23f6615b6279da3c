// sim::reachable: a collision-free way through the whole world, on a grid.
#include <gtest/gtest.h>

#include "saferpath/sim/reachability.h"
#include "sim_test_helpers.h"

namespace saferpath::sim {
namespace {

using testing::world_from_yaml;

// A wall across x = 2 from y = -2 to y = 2 - gap (thickness 0.1), closed box walls around
// [-1, 5] x [-2, 2]: the only way from x < 2 to x > 2 is the gap at the top.
World wall_with_gap(double gap) {
  const std::string top = std::to_string(2.0 - gap);
  return world_from_yaml(R"(
walls:
  - {points: [[-1, -2], [5, -2], [5, 2], [-1, 2]], closed: true, thickness: 0.1}
  - {points: [[2, -2], [2, )" + top + R"(]], thickness: 0.1}
)",
                         1);
}

bool past_the_wall(Point2 p) { return p.x > 3.0; }

TEST(Reachable, ThroughAGapOnlyWhenTheDiscFits) {
  const Bounds2 area{{-1.5, -2.5}, {5.5, 2.5}};
  // Free width of the gap: gap - 0.05 (wall half thickness at the closed wall's inner face
  // 2 - 0.05 and the inner wall's end cap). A disc of radius 0.15 needs more than 0.3.
  EXPECT_TRUE(reachable(wall_with_gap(0.5), area, 0.15, 0.02, {0, 0}, past_the_wall));
  EXPECT_FALSE(reachable(wall_with_gap(0.25), area, 0.15, 0.02, {0, 0}, past_the_wall));
  // A smaller disc passes the narrow gap.
  EXPECT_TRUE(reachable(wall_with_gap(0.25), area, 0.05, 0.02, {0, 0}, past_the_wall));
  // The start side is always reachable; a start inside an obstacle reaches nothing.
  EXPECT_TRUE(reachable(wall_with_gap(0.25), area, 0.15, 0.02, {0, 0}, [](Point2 p) { return p.x < 1.0; }));
  EXPECT_FALSE(reachable(wall_with_gap(0.5), area, 0.15, 0.02, {2.0, 0.0}, past_the_wall));
}

TEST(Reachable, LeavingARegionAndBadArguments) {
  const World open = world_from_yaml("cylinders:\n  - {centre: [1, 0], radius: 0.3}\n", 1);
  const Bounds2 area{{-3, -3}, {3, 3}};
  const Bounds2 region{{-1, -1}, {1, 1}};
  EXPECT_TRUE(reachable(open, area, 0.15, 0.05, {0, 0}, [&](Point2 p) { return !region.contains(p); }));
  EXPECT_THROW(reachable(open, Bounds2{}, 0.15, 0.05, {0, 0}, past_the_wall), std::invalid_argument);
  EXPECT_THROW(reachable(open, area, 0.15, 0.0, {0, 0}, past_the_wall), std::invalid_argument);
  EXPECT_THROW(reachable(open, area, 0.0, 0.05, {0, 0}, past_the_wall), std::invalid_argument);
}

}  // namespace
}  // namespace saferpath::sim
