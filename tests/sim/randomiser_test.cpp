// Randomised obstacles: deterministic per seed, inside the region, spaced, keep-clear.
#include "saferpath/sim/randomiser.h"

#include <gtest/gtest.h>

#include "saferpath/random.h"
#include "sim_test_helpers.h"

namespace saferpath::sim {
namespace {

using testing::world_from_yaml;

const char* kScene = R"(
walls:
  - points: [[-1, -2], [12, -2]]
  - points: [[-1, 2], [12, 2]]
randomisers:
  - kind: box
    count: 12
    region: [[0, -2], [10, 2]]
    size_x: [0.2, 0.6]
    size_y: [0.2, 0.4]
    height: [0.3, 1.2]
    min_spacing: 0.5
    keep_clear:
      - {centre: [0, 0], radius: 1.0}
      - {centre: [10, 0], radius: 1.0}
  - kind: cylinder
    count: 6
    region: [[0, -2], [10, 2]]
    radius: [0.1, 0.3]
    min_spacing: 0.5
    layer: prior
)";

bool same(const std::vector<Obstacle>& a, const std::vector<Obstacle>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Obstacle &x = a[i], &y = b[i];
    if (x.centre.x != y.centre.x || x.centre.y != y.centre.y || x.yaw != y.yaw || x.half_x != y.half_x ||
        x.half_y != y.half_y || x.radius != y.radius || x.height != y.height || x.layer != y.layer)
      return false;
  }
  return true;
}

TEST(Randomiser, SameSeedSameWorldOtherSeedOtherWorld) {
  EXPECT_TRUE(same(world_from_yaml(kScene, 42).obstacles(), world_from_yaml(kScene, 42).obstacles()));
  EXPECT_FALSE(same(world_from_yaml(kScene, 42).obstacles(), world_from_yaml(kScene, 43).obstacles()));
}

TEST(Randomiser, RespectsRegionSpacingKeepClearAndLayer) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const World world = world_from_yaml(kScene, seed);
    const std::vector<Obstacle>& all = world.obstacles();
    ASSERT_EQ(all.size(), 2u + 12u + 6u);
    std::vector<Obstacle> drawn(all.begin() + 2, all.end());
    for (std::size_t i = 0; i < drawn.size(); ++i) {
      const Obstacle& o = drawn[i];
      const Bounds2 b = o.bounds();
      EXPECT_GE(b.min.x, 0.0);
      EXPECT_LE(b.max.x, 10.0);
      EXPECT_GE(b.min.y, -2.0);
      EXPECT_LE(b.max.y, 2.0);
      EXPECT_GE(o.height, i < 12 ? 0.3 : 0.5);
      if (i < 12) {
        EXPECT_EQ(o.layer, Layer::kUnseen);
        EXPECT_EQ(o.shape, Obstacle::Shape::kBox);
        EXPECT_GE(2 * o.half_x, 0.2);
        EXPECT_LE(2 * o.half_x, 0.6);
        EXPECT_GE(o.signed_distance({0, 0}), 1.0);
        EXPECT_GE(o.signed_distance({10, 0}), 1.0);
      } else {
        EXPECT_EQ(o.layer, Layer::kPrior);
        EXPECT_EQ(o.shape, Obstacle::Shape::kCylinder);
        EXPECT_GE(o.radius, 0.1);
        EXPECT_LE(o.radius, 0.3);
      }
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_GE(outline_distance(o, drawn[j]), 0.5) << seed << ": " << i << ", " << j;
    }
  }
}

TEST(Randomiser, EachRandomiserHasItsOwnStream) {
  // Randomiser 0 draws the same obstacles whatever follows it.
  const std::string first_only = R"(
randomisers:
  - {count: 5, region: [[0, 0], [8, 8]], min_spacing: 0.2}
)";
  const std::string both = first_only + "  - {kind: cylinder, count: 5, region: [[0, 0], [8, 8]]}\n";
  const auto a = world_from_yaml(first_only, 9).obstacles();
  const auto b = world_from_yaml(both, 9).obstacles();
  ASSERT_EQ(b.size(), 10u);
  EXPECT_TRUE(same(a, std::vector<Obstacle>(b.begin(), b.begin() + 5)));
}

TEST(Randomiser, DrawIsAPureFunctionOfItsSeed) {
  RandomiserSpec spec;
  spec.count = 8;
  spec.region = {{-3, -3}, {3, 3}};
  spec.min_spacing = 0.3;
  const std::uint64_t seed = derive_seed(5, "world/randomisers/0");
  EXPECT_TRUE(same(draw_obstacles(spec, seed, {}, "r"), draw_obstacles(spec, seed, {}, "r")));
  const std::vector<Obstacle> drawn = draw_obstacles(spec, seed, {}, "r");
  EXPECT_EQ(drawn[3].source, "r#3");
  // Avoiding a box in the middle of the region keeps every draw min_spacing away from it.
  const Obstacle middle = Obstacle::box({0, 0}, 2, 2, 0, 1, {}, Layer::kPrior);
  for (const Obstacle& o : draw_obstacles(spec, seed, {middle}, "r")) EXPECT_GE(outline_distance(o, middle), 0.3);
}

TEST(Randomiser, ImpossiblePlacementIsAConfigErrorAtTheCount) {
  const std::string yaml =
      "randomisers:\n"
      "  - count: 50\n"
      "    region: [[0, 0], [1, 1]]\n"
      "    min_spacing: 0.5\n"
      "    max_attempts: 50\n";
  try {
    world_from_yaml(yaml, 1);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.diagnostics().at(0).location.line, 2) << e.what();
    EXPECT_NE(std::string(e.what()).find("could place only"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace saferpath::sim
