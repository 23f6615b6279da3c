// World queries against analytic answers and brute force; world files and their errors.
#include "saferpath/sim/world.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "saferpath/sim/camera_renderer.h"
#include "sim_test_helpers.h"

namespace saferpath::sim {
namespace {

using testing::world_from_yaml;
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(ObstacleOutline, SignedDistanceOfBoxAndCylinderIsAnalytic) {
  const Obstacle box = Obstacle::box({0, 0}, 2.0, 1.0, 0.0, 1.0, {}, Layer::kPrior);
  EXPECT_NEAR(box.signed_distance({3, 0}), 2.0, 1e-12);
  EXPECT_NEAR(box.signed_distance({2, 1.5}), std::hypot(1.0, 1.0), 1e-12);
  EXPECT_NEAR(box.signed_distance({0, 0}), -0.5, 1e-12);
  EXPECT_NEAR(box.signed_distance({0.9, 0.1}), -0.1, 1e-12);
  const Obstacle turned = Obstacle::box({1, 1}, 2.0, 1.0, M_PI / 2, 1.0, {}, Layer::kPrior);
  EXPECT_NEAR(turned.signed_distance({1, 4}), 2.0, 1e-12);
  EXPECT_NEAR(turned.signed_distance({3, 1}), 1.5, 1e-12);
  const Obstacle cyl = Obstacle::cylinder({1, -1}, 0.5, 1.0, {}, Layer::kPrior);
  EXPECT_NEAR(cyl.signed_distance({4, 3}), 4.5, 1e-12);
  EXPECT_NEAR(cyl.signed_distance({1, -1}), -0.5, 1e-12);
}

TEST(ObstacleOutline, DistanceBetweenOutlinesIsAnalytic) {
  const Obstacle a = Obstacle::box({0.5, 0.5}, 1, 1, 0, 1, {}, Layer::kPrior);
  EXPECT_NEAR(outline_distance(a, Obstacle::box({2.5, 1.0}, 1, 1, 0, 1, {}, Layer::kPrior)), 1.0, 1e-12);
  // A diamond (box turned 45°) whose left vertex points at a's right face.
  const Obstacle diamond = Obstacle::box({3.0, 0.5}, 1, 1, M_PI / 4, 1, {}, Layer::kPrior);
  EXPECT_NEAR(outline_distance(a, diamond), 3.0 - std::sqrt(0.5) - 1.0, 1e-12);
  EXPECT_NEAR(outline_distance(diamond, a), 3.0 - std::sqrt(0.5) - 1.0, 1e-12);
  // Corner to corner.
  EXPECT_NEAR(outline_distance(a, Obstacle::box({2.5, 2.5}, 1, 1, 0, 1, {}, Layer::kPrior)), std::sqrt(2.0), 1e-12);
  // Overlap by 0.2 along x: minus the penetration depth.
  EXPECT_NEAR(outline_distance(a, Obstacle::box({1.3, 0.5}, 1, 1, 0, 1, {}, Layer::kPrior)), -0.2, 1e-12);
  const Obstacle c = Obstacle::cylinder({3.0, 0.5}, 0.5, 1, {}, Layer::kPrior);
  EXPECT_NEAR(outline_distance(a, c), 1.5, 1e-12);
  EXPECT_NEAR(outline_distance(c, Obstacle::cylinder({3.0, 3.5}, 1.0, 1, {}, Layer::kPrior)), 1.5, 1e-12);
}

TEST(WorldClearance, PointAndFootprintClearanceAreAnalytic) {
  World world({}, {},
              {Obstacle::box({0, 0}, 2.0, 1.0, 0.0, 1.0, {}, Layer::kPrior),
               Obstacle::cylinder({6, 0}, 1.0, 1.0, {}, Layer::kUnseen)});
  EXPECT_NEAR(world.clearance({3, 0}), 2.0, 1e-12);
  EXPECT_NEAR(world.clearance({4, 0}), 1.0, 1e-12);  // the cylinder is nearer
  EXPECT_NEAR(world.clearance({4, 0}, LayerSet::only(Layer::kPrior)), 3.0, 1e-12);
  EXPECT_NEAR(world.clearance({0, 0.25}), -0.25, 1e-12);
  EXPECT_NEAR(world.clearance({-20, 0}), 19.0, 1e-12);  // far outside the grid
  EXPECT_EQ(world.clearance({0, 0}, LayerSet()), kInf);

  Footprint circle;
  circle.radius = 0.3;
  EXPECT_NEAR(world.footprint_clearance({3, 0, 1.0}, circle), 1.7, 1e-12);
  Footprint rect;
  rect.shape = Footprint::Shape::kRectangle;
  rect.length = 0.6;
  rect.width = 0.4;
  EXPECT_NEAR(world.footprint_clearance({3, 0, 0.0}, rect, LayerSet::only(Layer::kPrior)), 1.7, 1e-12);
  EXPECT_NEAR(world.footprint_clearance({3, 0, M_PI / 2}, rect, LayerSet::only(Layer::kPrior)), 1.8, 1e-12);
  // Rotated by 90° next to the cylinder: the rectangle's near face is 0.2 from its centre.
  EXPECT_NEAR(world.footprint_clearance({4.5, 0, M_PI / 2}, rect, LayerSet::only(Layer::kUnseen)), 0.3, 1e-12);
  EXPECT_TRUE(world.in_collision({1.2, 0, 0}, rect));
  EXPECT_FALSE(world.in_collision({1.4, 0, 0}, rect));
  EXPECT_EQ(world.nearest_to_footprint({4.5, 0, 0}, rect).obstacle, 1);
  EXPECT_EQ(World().clearance({0, 0}), kInf);
  EXPECT_NEAR(world.clearance({1e300, 0}), 1e300, 1e290);  // far away: still well defined
  EXPECT_TRUE(std::isnan(world.clearance({std::nan(""), 0})));
  EXPECT_TRUE(std::isnan(world.footprint_clearance({0, kInf, 0}, Footprint{})));
  EXPECT_TRUE(world.in_collision({0, kInf, 0}, Footprint{}));  // unknown counts as collision
}

// Many obstacles: the grid search must give exactly the brute-force minimum.
std::vector<Obstacle> scattered(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(-8, 8), size(0.1, 1.5), yaw(-3, 3), height(0.1, 2.0);
  std::vector<Obstacle> out;
  for (int i = 0; i < n; ++i) {
    const Layer layer = i % 3 == 0 ? Layer::kUnseen : Layer::kPrior;
    if (i % 2 == 0) {
      out.push_back(Obstacle::box({pos(rng), pos(rng)}, size(rng), size(rng), yaw(rng), height(rng), {}, layer));
    } else {
      out.push_back(Obstacle::cylinder({pos(rng), pos(rng)}, 0.5 * size(rng), height(rng), {}, layer));
    }
  }
  out.push_back(Obstacle::box({0, 9}, 20.0, 0.1, 0.0, 1.0, {}, Layer::kPrior));  // a long wall
  return out;
}

TEST(WorldClearance, GridSearchMatchesBruteForce) {
  const std::vector<Obstacle> obstacles = scattered(80, 3);
  World world({}, {}, obstacles);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> pos(-12, 12), angle(-3, 3);
  Footprint rect;
  rect.shape = Footprint::Shape::kRectangle;
  rect.length = 0.7;
  rect.width = 0.4;
  for (int k = 0; k < 2000; ++k) {
    const Point2 p{pos(rng), pos(rng)};
    const Pose2 pose{p.x, p.y, angle(rng)};
    const Obstacle outline = Obstacle::box(p, rect.length, rect.width, pose.theta, 1, {}, Layer::kPrior);
    double point_all = kInf, point_prior = kInf, rect_all = kInf;
    for (const Obstacle& o : obstacles) {
      point_all = std::min(point_all, o.signed_distance(p));
      if (o.layer == Layer::kPrior) point_prior = std::min(point_prior, o.signed_distance(p));
      rect_all = std::min(rect_all, outline_distance(outline, o));
    }
    ASSERT_NEAR(world.clearance(p), point_all, 1e-12) << p.x << ", " << p.y;
    ASSERT_NEAR(world.clearance(p, LayerSet::only(Layer::kPrior)), point_prior, 1e-12);
    ASSERT_NEAR(world.footprint_clearance(pose, rect), rect_all, 1e-12);
  }
}

TEST(WorldRayCast, GridTraversalMatchesOneWorldPerObstacle) {
  const std::vector<Obstacle> obstacles = scattered(60, 5);
  World world({}, {}, obstacles);
  std::vector<World> singles;
  for (const Obstacle& o : obstacles) singles.emplace_back(Floor{}, Colour{}, std::vector<Obstacle>{o});
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> pos(-10, 10), dir(-1, 1), z(0.05, 2.5);
  for (int k = 0; k < 3000; ++k) {
    const Vec3 origin{pos(rng), pos(rng), z(rng)};
    const Vec3 d{dir(rng), dir(rng), 0.3 * dir(rng)};
    const auto hit = world.cast_ray(origin, d, 1e3, LayerSet::only(Layer::kPrior));
    double expected = d.z < 0 ? -origin.z / d.z : kInf;
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      if (obstacles[i].layer != Layer::kPrior) continue;
      const auto h = singles[i].cast_ray(origin, d, 1e3);
      if (h) expected = std::min(expected, h->t);
    }
    if (expected > 1e3) {
      EXPECT_FALSE(hit.has_value());
    } else {
      ASSERT_TRUE(hit.has_value());
      ASSERT_NEAR(hit->t, expected, 1e-9);
    }
  }
}

TEST(WorldRayCast, RayPassesOverAShortBoxAndHitsItsTop) {
  World world({}, {}, {Obstacle::box({2.0, 0.0}, 2.0, 1.0, 0.0, 0.2, {}, Layer::kPrior)});
  // Horizontal at 0.5 m: over the 0.2 m box, into the sky.
  EXPECT_FALSE(world.cast_ray({0, 0, 0.5}, {1, 0, 0}, 100).has_value());
  // Slope 0.2: reaches z = 0.2 at x = 1.5, inside the box's outline (x in [1, 3]): its top.
  const auto top = world.cast_ray({0, 0, 0.5}, {1, 0, -0.2}, 100);
  ASSERT_TRUE(top.has_value());
  EXPECT_NEAR(top->t, 1.5, 1e-12);
  EXPECT_EQ(top->obstacle, 0);
  EXPECT_NEAR(top->normal.z, 1.0, 1e-12);
  // Slope 0.4: z = 0.1 at x = 1, so the front face.
  const auto face = world.cast_ray({0, 0, 0.5}, {1, 0, -0.4}, 100);
  ASSERT_TRUE(face.has_value());
  EXPECT_NEAR(face->t, 1.0, 1e-12);
  EXPECT_NEAR(face->normal.x, -1.0, 1e-12);
  // Slope 0.08 passes over the whole box (z = 0.26 at its back, x = 3); floor at x = 6.25.
  const auto floor = world.cast_ray({0, 0, 0.5}, {1, 0, -0.08}, 100);
  ASSERT_TRUE(floor.has_value());
  EXPECT_EQ(floor->obstacle, RayHit::kFloor);
  EXPECT_NEAR(floor->t, 6.25, 1e-12);
}

TEST(WorldFile, WallsBecomeOneBoxPerSegmentWithClosedCorners) {
  const World world = world_from_yaml(R"(
walls:
  - points: [[0, 0], [4, 0], [4, 3]]
    thickness: 0.2
    height: 2.0
    colour: [10, 20, 30]
cylinders:
  - {centre: [1, 2], radius: 0.25, layer: unseen}
)",
                                      1);
  ASSERT_EQ(world.obstacles().size(), 3u);
  EXPECT_EQ(world.obstacles()[0].source, "cylinders[0]");
  EXPECT_EQ(world.obstacles()[0].layer, Layer::kUnseen);
  EXPECT_EQ(world.obstacles()[1].source, "walls[0].segment0");
  EXPECT_NEAR(world.clearance({2, 1}), 0.9, 1e-12);  // 0.1 above the wall's centre line
  EXPECT_NEAR(world.clearance({3, 1}), 0.9, 1e-12);  // 1.0 from both segments' lines
  EXPECT_LT(world.clearance({4.05, -0.05}), 0.0);    // the outer corner is filled
  EXPECT_NEAR(world.clearance({1, 2}, LayerSet::only(Layer::kUnseen)), -0.25, 1e-12);
  EXPECT_EQ(world.obstacles()[2].colour.b, 30);
  const Bounds2 b = world.bounds(LayerSet::only(Layer::kPrior));
  EXPECT_NEAR(b.min.x, -0.1, 1e-12);
  EXPECT_NEAR(b.max.y, 3.1, 1e-12);
}

TEST(WorldFile, UnknownKeysNameFileLineAndColumn) {
  const std::string yaml =
      "boxes:\n"
      "  - centre: [1, 2]\n"
      "    size: [1, 1]\n"
      "    heigth: 2\n";
  try {
    world_from_yaml(yaml, 1);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    const ConfigDiagnostic& d = e.diagnostics()[0];
    EXPECT_EQ(d.location.file, "scene.yaml");
    EXPECT_EQ(d.location.line, 4);
    EXPECT_EQ(d.location.column, 5);
    EXPECT_NE(std::string(e.what()).find("scene.yaml:4:5"), std::string::npos) << e.what();
    EXPECT_NE(d.rule.find("height"), std::string::npos) << d.rule;  // the nearest valid key
  }
}

TEST(WorldFile, BadValuesAndMissingKeysAreAllReported) {
  const std::string yaml =
      "boxes:\n"
      "  - centre: [1, 2]\n"
      "    size: [1, -1]\n"
      "cylinders:\n"
      "  - centre: [0, 0]\n"
      "    layer: hidden\n";
  try {
    world_from_yaml(yaml, 1);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scene.yaml:3:"), std::string::npos) << what;  // size out of range
    EXPECT_NE(what.find("scene.yaml:6:"), std::string::npos) << what;  // unknown layer
    EXPECT_NE(what.find("radius"), std::string::npos) << what;         // missing radius
    EXPECT_GE(e.diagnostics().size(), 3u);
  }
}

TEST(WorldFile, SemanticErrorsNameTheValue) {
  const std::string yaml =
      "randomisers:\n"
      "  - count: 2\n"
      "    region: [[3, 0], [1, 2]]\n";
  try {
    world_from_yaml(yaml, 1);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.diagnostics().at(0).location.line, 3) << e.what();
    EXPECT_NE(std::string(e.what()).find("randomisers"), std::string::npos) << e.what();
  }
}

TEST(WorldFile, ExampleCorridorLoadsWithBothLayers) {
  const std::string path = std::string(SAFERPATH_SOURCE_DIR) + "/configs/scenes/example_corridor.yaml";
  const World a = World::load_file(path, 11);
  const World b = World::load_file(path, 11);
  int prior = 0, unseen = 0;
  for (const Obstacle& o : a.obstacles()) (o.layer == Layer::kPrior ? prior : unseen)++;
  EXPECT_GT(prior, 0);
  EXPECT_GT(unseen, 0);
  ASSERT_EQ(a.obstacles().size(), b.obstacles().size());
  for (std::size_t i = 0; i < a.obstacles().size(); ++i) {
    EXPECT_EQ(a.obstacles()[i].centre.x, b.obstacles()[i].centre.x);
    EXPECT_EQ(a.obstacles()[i].centre.y, b.obstacles()[i].centre.y);
  }
  // The file keeps 0.6 m around the start (0, 0) and the goal (10, 0) clear.
  EXPECT_GE(a.clearance({0, 0}), 0.6 - 1e-12);
  EXPECT_GE(a.clearance({10, 0}), 0.6 - 1e-12);
  // Looking down the corridor from the start, the end wall (x = 10.95) or an obstacle before
  // it is seen on the horizon row.
  const CameraRenderer renderer(testing::level_camera());
  const RenderedFrame f = renderer.render(a, {0, 0, 0});
  const float ahead = f.depth.at<float>(48, 48);
  EXPECT_GT(ahead, 0.5f);
  EXPECT_LE(ahead, 10.95f - 0.1f + 1e-4f);
}

}  // namespace
}  // namespace saferpath::sim
