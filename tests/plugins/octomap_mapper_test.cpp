// The `octomap` mapper and its parts: the memory's metric scores and ray clearing with known
// answers, the two scan sources on rendered images, the fusion rules of its field, and the
// plugin remembering a box it has passed (docs/algorithms.md, "Metric memory").
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "cpu_features.h"
#include "fused_lookup.h"
#include "memory_parameters.h"
#include "occupancy_memory.h"
#include "octomap_score_field.h"
#include "saferpath/config_error.h"
#include "saferpath/traversability_mapper.h"
#include "scan_sources.h"
#include "tsm_test_support.h"

namespace saferpath::octomap_memory {
namespace {

using octomap::point3d;

// A volumetric memory (every layer of the band read) with a 10 m window.
MemorySettings small_settings() {
  MemorySettings s = octomap_memory::memory_defaults();
  s.planar = false;
  s.window = 10.0;
  s.field_radius = 3.0;
  return s;
}

octomap::Pointcloud cloud(std::initializer_list<point3d> points) {
  octomap::Pointcloud c;
  for (const point3d& p : points) c.push_back(p);
  return c;
}

// The grid cell (score, known) at an odometry point.
struct Cell {
  double score;
  bool known;
};
Cell at(const MetricGrid& g, double x, double y) {
  const int c = static_cast<int>(std::lround((x - g.origin.x) / g.resolution));
  const int r = static_cast<int>(std::lround((y - g.origin.y) / g.resolution));
  EXPECT_TRUE(c >= 0 && c < g.score.cols && r >= 0 && r < g.score.rows) << x << ", " << y;
  return {g.score.at<float>(r, c), g.known.at<unsigned char>(r, c) != 0};
}

TEST(OccupancyMemory, ScoreIsTheMetricClearanceBeyondTheNearestOccupiedVoxel) {
  OccupancyMemory memory(small_settings());
  // One ray at 0.2 m height along +x ending at x = 2.0 (inside the voxel [2.0, 2.05)).
  memory.insert({0.0f, 0.0f, 0.2f}, cloud({{2.01f, 0.01f, 0.2f}}), {});
  const MetricGrid g = memory.snapshot({0.0, 0.0});
  EXPECT_DOUBLE_EQ(g.resolution, 0.05);
  // The occupied voxel's column: +half a voxel / clearance_scale (1 m).
  EXPECT_NEAR(at(g, 2.025, 0.025).score, 0.025, 1e-6);
  // d metres (between voxel centres) away: 0.025 - d.
  EXPECT_NEAR(at(g, 2.425, 0.025).score, 0.025 - 0.4, 1e-6);
  EXPECT_NEAR(at(g, 2.025, -0.275).score, 0.025 - 0.3, 1e-6);
  EXPECT_NEAR(at(g, 2.175, 0.225).score, 0.025 - 0.25, 1e-6);  // a 3-4-5 triangle of voxels
  EXPECT_NEAR(at(g, -2.0, 2.0).score, 0.025 - 0.5, 1e-6);     // beyond max_clearance (0.5 m)
  MemorySettings wide = small_settings();
  wide.max_clearance = 1.0;
  OccupancyMemory far_seeing(wide);
  far_seeing.insert({0.0f, 0.0f, 0.2f}, cloud({{2.01f, 0.01f, 0.2f}}), {});
  const MetricGrid h = far_seeing.snapshot({0.0, 0.0});
  EXPECT_NEAR(at(h, 2.825, 0.625).score, 0.025 - 1.0, 1e-6);  // 0.8 by 0.6: 1 m
  EXPECT_NEAR(at(h, -2.0, 2.0).score, 0.025 - 1.0, 1e-6);     // at max_clearance
  // Known: the ray's columns and its end; not a column beside it.
  EXPECT_TRUE(at(g, 1.0, 0.025).known);
  EXPECT_TRUE(at(g, 2.025, 0.025).known);
  EXPECT_FALSE(at(g, 1.0, 1.0).known);
  EXPECT_FALSE(at(g, 2.5, 0.025).known);
}

TEST(OccupancyMemory, PointsOutsideTheBandAndFreeEndsMarkNoObstacle) {
  OccupancyMemory memory(small_settings());
  // A hit on the floor (z = 0.02, below band_min 0.05) and one above the band, given as hits:
  // they still end rays in occupied voxels of the tree, but not in the band the scores read.
  memory.insert({0.0f, 0.0f, 0.2f}, cloud({{1.0f, 0.0f, 0.02f}, {1.0f, 1.0f, 0.8f}}), cloud({{0.0f, -1.5f, 0.2f}}));
  const MetricGrid g = memory.snapshot({0.0, 0.0});
  EXPECT_NEAR(at(g, 1.025, 0.025).score, 0.025 - 0.5, 1e-6);
  EXPECT_NEAR(at(g, 0.025, -1.475).score, 0.025 - 0.5, 1e-6);  // a free end is not a hit
  EXPECT_TRUE(at(g, 0.025, -1.0).known);
}

TEST(OccupancyMemory, AVoxelSeenOccupiedAndThenSeenFreeClears) {
  MemorySettings s = small_settings();  // prob_hit 0.7 (log-odds +0.847), prob_miss 0.4 (-0.405)
  OccupancyMemory memory(s);
  memory.insert({0.0f, 0.0f, 0.2f}, cloud({{2.01f, 0.01f, 0.2f}}), {});
  // Rays through the voxel to x = 3: after two passes the log-odds are +0.037 (still occupied),
  // after three -0.368 (free).
  for (int pass = 1; pass <= 3; ++pass) {
    memory.insert({0.0f, 0.0f, 0.2f}, {}, cloud({{3.01f, 0.01f, 0.2f}}));
    const double score = at(memory.snapshot({0.0, 0.0}), 2.025, 0.025).score;
    if (pass < 3)
      EXPECT_NEAR(score, 0.025, 1e-6) << "pass " << pass;
    else
      EXPECT_NEAR(score, 0.025 - 0.5, 1e-6);
  }
}

TEST(OccupancyMemory, APlanarMemoryReadsTheLayerAtItsHeightOnly) {
  MemorySettings s = small_settings();
  s.planar = true;
  OccupancyMemory memory(s);
  EXPECT_NEAR(memory.planar_height(), 0.275, 1e-9);  // the layer [0.25, 0.30) holds the band's middle
  memory.insert({0.0f, 0.0f, 0.275f}, cloud({{2.01f, 0.01f, 0.275f}}), {});
  memory.insert({0.0f, 0.0f, 0.2f}, cloud({{0.01f, 1.01f, 0.2f}}), {});  // another layer: not read
  const MetricGrid g = memory.snapshot({0.0, 0.0});
  EXPECT_NEAR(at(g, 2.025, 0.025).score, 0.025, 1e-6);
  EXPECT_NEAR(at(g, 0.025, 1.025).score, 0.025 - 0.5, 1e-6);
  EXPECT_FALSE(at(g, 0.025, 0.5).known);
}

TEST(OccupancyMemory, TheWindowFollowsTheRobotAndKeepsTheMap) {
  OccupancyMemory memory(small_settings());  // window 10 m: rebuilt when within 4 m of its border
  memory.insert({0.0f, 0.0f, 0.2f}, cloud({{2.01f, 0.01f, 0.2f}}), {});
  EXPECT_NEAR(at(memory.snapshot({0.0, 0.0}), 2.025, 0.025).score, 0.025, 1e-6);
  EXPECT_EQ(memory.window_builds(), 1u);
  EXPECT_NEAR(at(memory.snapshot({0.9, 0.0}), 2.025, 0.025).score, 0.025, 1e-6);
  EXPECT_EQ(memory.window_builds(), 1u);
  const MetricGrid moved = memory.snapshot({3.0, 0.5});  // 3 m along: a new window around it
  EXPECT_EQ(memory.window_builds(), 2u);
  EXPECT_NEAR(at(moved, 2.025, 0.025).score, 0.025, 1e-6);
  EXPECT_TRUE(at(moved, 1.0, 0.025).known);  // the known mask is rebuilt from the tree
  memory.clear();
  EXPECT_FALSE(at(memory.snapshot({3.0, 0.5}), 2.025, 0.025).known);
}

TEST(OccupancyMemory, RefusesSettingsItCannotHonour) {
  MemorySettings s = small_settings();
  s.window = 7.0;  // < 2 (3 + 0.5 + 0.05)
  EXPECT_THROW(OccupancyMemory{s}, std::invalid_argument);
  s = small_settings();
  s.band_min = 0.28, s.band_max = 0.32;  // voxel centres lie at 0.025 + 0.05 k: none in between
  EXPECT_THROW(OccupancyMemory{s}, std::invalid_argument);
}

// The Go2 scene camera of the TSM tests: 96x96, 0.40 m high, pitched 10 degrees down.
TEST(DepthScanner, VolumetricBandHitsFloorEndsAndSkyRays) {
  const CameraModel camera = test::scene_camera();
  const test::RenderedScene r = test::render(camera, test::Scene{{test::Box{1.5, 1.8, -0.4, 0.4, 0.3}}, 0.0});
  DepthScanner scanner(camera, 1, 0.05, 0.5, 4.0, std::nullopt);
  const Scan scan = scanner.scan(r.depth, Pose2{10.0, -2.0, M_PI / 2});  // facing odometry +y
  EXPECT_NEAR(scan.origin.x(), 10.0, 1e-6);
  EXPECT_NEAR(scan.origin.y(), -2.0 + 0.08, 1e-6);
  EXPECT_NEAR(scan.origin.z(), 0.40, 1e-6);
  ASSERT_GT(scan.hits.size(), 100u);
  for (const point3d& p : scan.hits) {
    // On the box's front face or top (robot x 1.5-1.8, |y| <= 0.4, z <= 0.3): robot (x, y) is
    // odometry (10 - y, -2 + x).
    EXPECT_GE(p.y(), -0.5 - 1e-3);
    EXPECT_LE(p.y(), -0.2 + 1e-3);
    EXPECT_NEAR(p.x(), 10.0, 0.4 + 1e-3);
    EXPECT_GE(p.z(), 0.05 - 1e-6);
    EXPECT_LE(p.z(), 0.3 + 1e-3);
  }
  // Everything else is the floor (z = 0) or sky rays cut beyond 4 m.
  int floor = 0, sky = 0;
  for (const point3d& p : scan.free_ends) {
    if (std::abs(p.z()) < 1e-4 || (p.z() < 0.05 && p.z() > -1e-4)) ++floor;
    else if ((p - scan.origin).norm() > 4.0) ++sky;
  }
  EXPECT_EQ(floor + sky + static_cast<int>(scan.hits.size()), 96 * 96);
  EXPECT_GT(sky, 0);
  const cv::Mat wrong(4, 4, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(scanner.scan(wrong, {}), std::invalid_argument);
}

TEST(DepthScanner, PlanarScanIsTheNearestBandHitPerAzimuth) {
  const CameraModel camera = test::scene_camera();
  // A wall across at x = 2 and a box 1.2-1.5 m ahead on the right (|y| in [0.2, 0.5]).
  const test::RenderedScene r = test::render(camera, test::Scene{{test::Box{1.2, 1.5, -0.5, -0.2, 0.3}}, 2.0});
  DepthScanner scanner(camera, 1, 0.05, 0.5, 4.0, 0.275);
  const Scan scan = scanner.scan(r.depth, Pose2{});
  EXPECT_NEAR(scan.origin.z(), 0.275, 1e-6);
  // One azimuth bin per column; a few narrow bins near the image centre get no pixel.
  ASSERT_GT(scan.hits.size(), 80u);
  ASSERT_LE(scan.hits.size(), 96u);
  int on_box = 0;
  for (const point3d& p : scan.hits) {
    EXPECT_FLOAT_EQ(p.z(), 0.275f);
    const bool box = p.x() < 1.9f;
    if (box) {
      ++on_box;
      // The box's front face (x = 1.2) or its left face (y = -0.2), whichever a bin sees first.
      EXPECT_TRUE(std::abs(p.x() - 1.2) < 1e-3 || std::abs(p.y() + 0.2) < 1e-3) << p.x() << ", " << p.y();
    } else {
      EXPECT_NEAR(p.x(), 2.0, 1e-3);
    }
  }
  EXPECT_GT(on_box, 5);
  // An open floor: free extents only, each at most twice the range.
  const test::RenderedScene open = test::render(camera, test::Scene{{}, 0.0});
  const Scan free = scanner.scan(open.depth, Pose2{});
  EXPECT_EQ(free.hits.size(), 0u);
  // The same bins have pixels; the wall scene's bins without a hit are the outermost, which
  // (pitched camera) hold only the bottom rows' near-floor pixels, free short of the wall.
  EXPECT_EQ(free.free_ends.size(), scan.hits.size() + scan.free_ends.size());
  for (const point3d& p : scan.free_ends) EXPECT_LT(p.x(), 2.0f);
  for (const point3d& p : free.free_ends) EXPECT_LE((p - free.origin).norm(), 8.0 + 1e-3);
}

TEST(GroundBoundaryScanner, PlacesAWallAtItsDistanceFromARenderedImage) {
  const CameraModel camera = test::scene_camera();
  const test::RenderedScene r = test::render(camera, test::Scene{{}, 2.0});  // a wall across at x = 2
  cv::Mat score(r.floor.size(), CV_32FC1);
  for (int v = 0; v < score.rows; ++v)
    for (int u = 0; u < score.cols; ++u) score.at<float>(v, u) = r.floor.at<unsigned char>(v, u) ? -0.5f : 0.5f;
  GroundBoundaryScanner scanner(camera, 0.2, 4.0);
  const Scan scan = scanner.scan(score, Pose2{});
  ASSERT_EQ(scan.hits.size(), 96u);  // every column ends at the wall
  EXPECT_EQ(scan.free_ends.size(), 0u);
  // One pixel at 2 m covers ~0.16 m of floor for this camera: the boundary lies within it.
  for (const point3d& p : scan.hits) {
    EXPECT_NEAR(p.x(), 2.0, 0.17);
    EXPECT_FLOAT_EQ(p.z(), 0.2f);
  }
  // An open floor: free columns, cut at the range, no hit.
  const test::RenderedScene open = test::render(camera, test::Scene{{}, 0.0});
  for (int v = 0; v < score.rows; ++v)
    for (int u = 0; u < score.cols; ++u) score.at<float>(v, u) = open.floor.at<unsigned char>(v, u) ? -0.5f : 0.5f;
  const Scan far = scanner.scan(score, Pose2{});
  EXPECT_EQ(far.hits.size(), 0u);
  EXPECT_EQ(far.free_ends.size(), 96u);
  EXPECT_THROW(scanner.scan(cv::Mat(), {}), std::invalid_argument);
}

// The fusion rules, with a current field that observes x in [1, 3] only.
class ViewField final : public ScoreField {
 public:
  explicit ViewField(double value) : value_(value) {}
  void score(const Point2* p, std::size_t n, double* s) const override {
    for (std::size_t i = 0; i < n; ++i) s[i] = is_observed(p[i]) ? value_ : 0.9;
  }
  bool is_observed(Point2 p) const override { return p.x >= 1.0 && p.x <= 3.0 && std::abs(p.y) <= 1.0; }
  std::string describe() const override { return "view"; }

 private:
  double value_;
};

MetricGrid memory_with_box_beside() {
  OccupancyMemory memory(small_settings());
  memory.insert({0.0f, 0.0f, 0.2f}, cloud({{0.01f, 0.51f, 0.2f}}), {});  // hit at (0, 0.5): beside the robot
  return memory.snapshot({0.0, 0.0});
}

TEST(OctomapScoreField, InViewTheMoreConservativeWinsOutOfViewTheMemoryElseThePolicy) {
  const auto view = std::make_shared<ViewField>(-0.8);
  const OctomapScoreField f(view, Pose2{}, memory_with_box_beside(), {}, "test");
  EXPECT_NEAR(f.score({0.025, 0.525}), 0.025, 1e-6);         // out of view, known: the memory
  EXPECT_NEAR(f.score({0.025, 0.275}), 0.025 - 0.25, 1e-6);  // the ray's column, 0.25 m from the hit
  EXPECT_DOUBLE_EQ(f.score({2.0, 0.0}), -0.8);               // in view, memory unknown: the frame
  EXPECT_DOUBLE_EQ(f.score({-1.0, 0.0}), 0.9);               // never observed: the current field's value
  EXPECT_TRUE(f.is_observed({0.025, 0.3}));
  EXPECT_FALSE(f.is_observed({-1.0, 0.0}));
  const OctomapScoreField obstacle(view, Pose2{}, memory_with_box_beside(), {UnobservedPolicy::Kind::kValue, 1.0}, "t");
  EXPECT_DOUBLE_EQ(obstacle.score({-1.0, 0.0}), 1.0);
  EXPECT_DOUBLE_EQ(obstacle.score({std::numeric_limits<double>::infinity(), 0.0}), 1.0);  // non-finite: obstacle
  // In view and known: the larger score. The frame says -0.8; the memory, 0.45 m from the hit, -0.425.
  const auto wide = std::make_shared<ViewField>(-0.8);
  const OctomapScoreField moved(wide, Pose2{-2.0, 0.0, 0.0}, memory_with_box_beside(), {}, "t");
  EXPECT_NEAR(moved.score({2.025, 0.075}), 0.025 - 0.45, 1e-6);
  // in_view: current — the frame alone inside the view, the memory outside it.
  const OctomapScoreField frame_first(wide, Pose2{-2.0, 0.0, 0.0}, memory_with_box_beside(), {}, "t",
                                      InViewFusion::kCurrent);
  EXPECT_DOUBLE_EQ(frame_first.score({2.025, 0.075}), -0.8);
  const OctomapScoreField frame_first_here(wide, Pose2{}, memory_with_box_beside(), {}, "t", InViewFusion::kCurrent);
  EXPECT_NEAR(frame_first_here.score({0.025, 0.275}), 0.025 - 0.25, 1e-6);  // out of view: the memory
}

// A current field with a score that varies everywhere and a wedge-shaped view (x > |y|, x < 2).
class WedgeField final : public ScoreField {
 public:
  void score(const Point2* p, std::size_t n, double* s) const override {
    for (std::size_t i = 0; i < n; ++i)
      s[i] = is_finite(p[i]) ? (is_observed(p[i]) ? 0.6 * std::sin(3 * p[i].x + 2 * p[i].y) : 0.9) : 1.0;
  }
  bool is_observed(Point2 p) const override { return p.x > std::abs(p.y) && p.x < 2.0; }
  std::string describe() const override { return "wedge"; }
  using ScoreField::score;
};

// Points over and beyond a memory's grid, and the ones a look-up must survive.
std::vector<Point2> fusion_probe_points() {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(-7.0, 7.0);
  std::vector<Point2> points(1021);  // not a multiple of 4 or 8
  for (Point2& p : points) p = {coordinate(rng), coordinate(rng) * 0.4};
  points[2] = {std::nan(""), 0.0};
  points[5] = {0.3, INFINITY};
  points[8] = {-INFINITY, -INFINITY};
  points[13] = {0.0, 0.0};
  return points;
}

// score()'s batch fusion gives bit for bit what the per-point rule of the class comment says
// from its parts (the current field's score and visibility, memory_score()), for every
// policy, through a rotated capture pose, on points over, at the edge of and beyond the grid.
TEST(OctomapScoreField, BatchFusionIsTheRuleFromItsPartsBitForBit) {
  OccupancyMemory memory(small_settings());
  octomap::Pointcloud fan;
  for (int k = 0; k < 90; ++k)
    fan.push_back(point3d(static_cast<float>(2.5 * std::cos(k * M_PI / 45)), static_cast<float>(2.5 * std::sin(k * M_PI / 45)), 0.2f));
  memory.insert({0.0f, 0.0f, 0.2f}, cloud({{0.01f, 0.51f, 0.2f}, {1.21f, -0.39f, 0.2f}}), fan);
  const MetricGrid grid = memory.snapshot({0.0, 0.0});
  const auto current = std::make_shared<WedgeField>();
  const std::vector<Point2> points = fusion_probe_points();
  struct Case {
    UnobservedPolicy unobserved;
    InViewFusion in_view;
  };
  for (const Case& c : {Case{{}, InViewFusion::kMax}, Case{{UnobservedPolicy::Kind::kValue, -0.3}, InViewFusion::kMax},
                        Case{{}, InViewFusion::kCurrent}}) {
    const OctomapScoreField f(current, Pose2{0.4, -0.2, 0.7}, grid, c.unobserved, "t", c.in_view);
    std::vector<double> batch(points.size());
    f.score(points.data(), points.size(), batch.data());
    std::size_t known_in_view = 0, known_out = 0, unknown = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Point2 p = points[i];
      double expected = 1.0;
      if (is_finite(p)) {
        const double now = current->score(p);
        double remembered = 0.0;
        const bool known = f.memory_score(p, remembered, nullptr);
        if (current->is_observed(p)) {
          expected = known && c.in_view == InViewFusion::kMax && remembered > now ? remembered : now;
          known_in_view += known ? 1 : 0;
        } else if (known) {
          expected = remembered;
          ++known_out;
        } else {
          expected = c.unobserved.kind == UnobservedPolicy::Kind::kCurrent ? now : c.unobserved.value;
          ++unknown;
        }
      }
      ASSERT_EQ(std::memcmp(&expected, &batch[i], sizeof(double)), 0)
          << "point " << i << " (" << p.x << ", " << p.y << "): " << expected << " vs " << batch[i];
    }
    EXPECT_GT(known_in_view, 20u);  // every branch is exercised
    EXPECT_GT(known_out, 50u);
    EXPECT_GT(unknown, 50u);
  }
}

#if defined(__x86_64__) || defined(__i386__)
// Each vectorised fusion this CPU has gives bit for bit the portable values.
TEST(OctomapScoreField, EveryInstructionSetGivesThePortableFusionBitForBit) {
  OccupancyMemory memory(small_settings());
  octomap::Pointcloud fan;
  for (int k = 0; k < 90; ++k)
    fan.push_back(point3d(static_cast<float>(2.5 * std::cos(k * M_PI / 45)), static_cast<float>(2.5 * std::sin(k * M_PI / 45)), 0.2f));
  memory.insert({0.0f, 0.0f, 0.2f}, cloud({{0.01f, 0.51f, 0.2f}}), fan);
  const OctomapScoreField f(std::make_shared<WedgeField>(), Pose2{-0.3, 0.1, -2.1}, memory.snapshot({0.0, 0.0}),
                            {UnobservedPolicy::Kind::kValue, 0.25}, "t");
  const std::vector<Point2> points = fusion_probe_points();
  std::vector<double> current(points.size()), in_view(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    current[i] = 0.01 * static_cast<double>(i % 200) - 1.0;
    in_view[i] = i % 3 == 0 ? 1.0 : 0.0;
  }
  std::vector<double> portable(points.size());
  fuse_portable(f.look_up(), &points[0].x, points.size(), current.data(), in_view.data(), portable.data());
  using Kernel = std::size_t (*)(const FusedLookUp&, const double*, std::size_t, const double*, const double*, double*);
  std::vector<std::pair<const char*, Kernel>> kernels;
  if (simd::cpu_has_avx2()) kernels.push_back({"avx2", &fuse_avx2});
  if (simd::cpu_has_avx512f()) kernels.push_back({"avx512", &fuse_avx512});
  if (kernels.empty()) GTEST_SKIP() << "no vector instruction set on this CPU";
  for (const auto& [name, kernel] : kernels) {
    std::vector<double> vector(points.size(), -99.0);
    const std::size_t done = kernel(f.look_up(), &points[0].x, points.size(), current.data(), in_view.data(), vector.data());
    ASSERT_GT(done, points.size() - 8) << name;
    for (std::size_t i = 0; i < done; ++i)
      ASSERT_EQ(std::memcmp(&portable[i], &vector[i], sizeof(double)), 0)
          << name << " point " << i << ": " << portable[i] << " vs " << vector[i];
    for (std::size_t i = done; i < points.size(); ++i) EXPECT_EQ(vector[i], -99.0) << name;
  }
}
#endif

TEST(OctomapScoreField, MemoryIsReadThroughTheCapturePoseWithTheRotatedGradient) {
  // A known disc of radius 1.5 m (free rays in every direction) around the hit at (0, 0.5).
  OccupancyMemory memory(small_settings());
  octomap::Pointcloud fan;
  for (int k = 0; k < 180; ++k)
    fan.push_back(point3d(static_cast<float>(1.5 * std::cos(k * M_PI / 90)), static_cast<float>(1.5 * std::sin(k * M_PI / 90)), 0.2f));
  memory.insert({0.0f, 0.0f, 0.2f}, cloud({{0.01f, 0.51f, 0.2f}}), fan);
  const auto view = std::make_shared<ViewField>(-0.8);
  // The robot at (0.5, 0.5) facing odometry +y: robot (x, y) is odometry (0.5 - y, 0.5 + x).
  const Pose2 capture{0.5, 0.5, M_PI / 2};
  const OctomapScoreField f(view, capture, memory.snapshot({0.0, 0.0}), {}, "t");
  EXPECT_NEAR(f.score({0.025, 0.475}), 0.025, 1e-6);  // the hit's voxel centre (0.025, 0.525)
  for (const Point2 p : {Point2{0.31, 0.41}, Point2{-0.21, 0.73}, Point2{0.21, 0.22}}) {
    double s = 0.0;
    Point2 g;
    ASSERT_TRUE(f.memory_score(p, s, &g)) << p.x << ", " << p.y;
    const double h = 1e-6;
    double sp = 0, sm = 0;
    ASSERT_TRUE(f.memory_score({p.x + h, p.y}, sp, nullptr) && f.memory_score({p.x - h, p.y}, sm, nullptr));
    EXPECT_NEAR(g.x, (sp - sm) / (2 * h), 1e-5) << p.x << ", " << p.y;
    ASSERT_TRUE(f.memory_score({p.x, p.y + h}, sp, nullptr) && f.memory_score({p.x, p.y - h}, sm, nullptr));
    EXPECT_NEAR(g.y, (sp - sm) / (2 * h), 1e-5) << p.x << ", " << p.y;
    EXPECT_GT(std::hypot(g.x, g.y), 0.5);  // near the hit the clearance changes about 1:1 with distance
  }
}

// The plugin around `tsm` (ground-truth depth) with the scene camera.
class OctomapMapperTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new PluginRegistry(Logger(LogLevel::kOff));
    registry_->load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
  }
  static void TearDownTestSuite() { delete registry_; }
  OctomapMapperTest() { robot_.camera = test::scene_camera(); }
  std::unique_ptr<TraversabilityMapper> make(const std::string& extra = "",
                                             const std::string& mapper = "{plugin: tsm, depth: sim_depth}") {
    return test::make_plugin<TraversabilityMapper>(*registry_, robot_,
                                                   "{plugin: octomap, mapper: " + mapper + extra + "}", 1);
  }
  // The frame seen from odometry pose (x, 0, 0) of a world with one box (odometry frame).
  Observation frame(double x, std::uint64_t sequence, bool with_depth = true) const {
    const test::Box box{1.5 - x, 1.8 - x, 0.32, 0.62, 0.3};
    const test::RenderedScene r = test::render(robot_.camera, test::Scene{{box}, 0.0});
    Observation o;
    o.sequence = sequence;
    o.time = 0.1 * static_cast<double>(sequence);
    o.rgb = cv::Mat(r.depth.size(), CV_8UC3, cv::Scalar(90, 90, 90));
    o.depth = r.depth;
    o.state.pose = {x, 0.0, 0.0};
    if (!with_depth) o.depth = cv::Mat();
    return o;
  }
  static PluginRegistry* registry_;
  RobotDescription robot_;
};
PluginRegistry* OctomapMapperTest::registry_ = nullptr;

// Drives past the box (frames at odometry x = 0, 0.8, 1.65) and checks that the box's right face
// y = 0.32 (odometry), now 0.32 m to the robot's left and out of view, is still remembered.
void expect_box_remembered_beside(TraversabilityMapper& mapper, const std::function<Observation(double, int)>& frame,
                                  bool with_middle_frame) {
  mapper.map(frame(0.0, 0));
  if (with_middle_frame) mapper.map(frame(0.8, 1));
  const auto beside = mapper.map(frame(1.65, 2));
  // Occupied within one voxel of robot (0, 0.32).
  double best = -1.0;
  for (double x = -0.05; x <= 0.051; x += 0.025)
    for (double y = 0.27; y <= 0.371; y += 0.025) best = std::max(best, beside->score({x, y}));
  EXPECT_GT(best, 0.0);
  // 0.17 m to its right, the memory's clearance: 0.025 - d, d between 0.10 and 0.20 (voxels).
  const double gap = beside->score({0.0, 0.15});
  EXPECT_GT(gap, 0.025 - 0.20 - 1e-6);
  EXPECT_LT(gap, 0.025 - 0.10 + 1e-6);
  EXPECT_TRUE(beside->is_observed({0.0, 0.32}));
}

TEST_F(OctomapMapperTest, ABoxSeenAheadIsStillAtItsPlaceWhenTheRobotPassesIt) {
  const auto frames = [this](double x, int i) { return frame(x, static_cast<std::uint64_t>(i)); };
  auto planar = make();
  // A level scan sees the side face at a grazing angle from the start: the frame at 0.8 m gives it
  // its points, as a laser scanner would need.
  expect_box_remembered_beside(*planar, frames, true);
  auto volumetric = make(", depth_mode: volumetric");
  expect_box_remembered_beside(*volumetric, frames, false);
  // The per-frame TSM alone does not see the face there.
  auto tsm = test::make_plugin<TraversabilityMapper>(*registry_, robot_, "{plugin: tsm, depth: sim_depth}", 1);
  EXPECT_FALSE(tsm->map(frame(1.65, 1))->is_observed({0.0, 0.32}));
  // After reset the mapper has forgotten it.
  planar->reset();
  EXPECT_FALSE(planar->map(frame(1.65, 3))->is_observed({0.0, 0.32}));
}

TEST_F(OctomapMapperTest, SameFramesGiveTheSameField) {
  auto a = make(), b = make();
  std::shared_ptr<const ScoreField> fa, fb;
  for (int i = 0; i < 4; ++i) {
    fa = a->map(frame(0.4 * i, i));
    fb = b->map(frame(0.4 * i, i));
  }
  for (double x = -1.0; x <= 3.0; x += 0.13)
    for (double y = -1.0; y <= 1.0; y += 0.11) EXPECT_EQ(fa->score({x, y}), fb->score({x, y}));
}

TEST_F(OctomapMapperTest, GroundProjectionSourceRemembersTheBoxFromTheFieldAlone) {
  // The TSM reads the depth image (sim_depth); the memory is fed by the visual scan only.
  auto mapper = make(", source: ground_projection");
  mapper->map(frame(0.0, 0));
  mapper->map(frame(0.8, 1));
  const auto beside = mapper->map(frame(1.65, 2));
  // The visual scan sees the box's base edges (its front x = 1.5 and right y = 0.3 faces):
  // beside the robot now, within a pixel's floor footprint.
  double best = -1.0;
  for (double y = 0.2; y <= 0.451; y += 0.05) best = std::max(best, beside->score({-0.1, y}));
  EXPECT_GT(best, -0.05);
  auto depth_only = make(", source: depth", "none");
  EXPECT_THROW(depth_only->map(frame(0.0, 0, false)), std::runtime_error);
  auto no_image = make(", source: ground_projection", "none");  // the `none` field has no image
  EXPECT_THROW(no_image->map(frame(0.0, 0, false)), std::invalid_argument);
}

TEST_F(OctomapMapperTest, UnobservedPolicyAnswersWhatNothingSaw) {
  auto obstacle = make(", unobserved: obstacle");
  auto free_space = make(", unobserved: free");
  EXPECT_DOUBLE_EQ(obstacle->map(frame(0.0, 0))->score({-3.0, 2.0}), 1.0);
  EXPECT_DOUBLE_EQ(free_space->map(frame(0.0, 0))->score({-3.0, 2.0}), -1.0);
}

TEST_F(OctomapMapperTest, WritesEachEpisodesMapWhenAsked) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "saferpath_octomap_test_maps";
  std::filesystem::remove_all(dir);
  {
    auto mapper = make(", write_maps: " + dir.string());
    mapper->map(frame(0.0, 0));
    mapper->reset();
    mapper->map(frame(0.0, 0));
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "octomap_0.bt"));
  EXPECT_TRUE(std::filesystem::exists(dir / "octomap_1.bt"));
  octomap::OcTree read(0.05);
  EXPECT_TRUE(read.readBinary((dir / "octomap_0.bt").string()));
  EXPECT_GT(read.size(), 100u);
  std::filesystem::remove_all(dir);
}

TEST_F(OctomapMapperTest, ConfigErrorsNameTheKey) {
  try {
    make(", resolution: 0.1, band_min: 0.2, band_max: 0.25");
    FAIL() << "accepted a band thinner than a voxel";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("band_max"), std::string::npos) << e.what();
  }
  try {
    make(", window: 4");
    FAIL() << "accepted a window smaller than the field";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("window"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make(", resolution: 0.01, window: 200"), ConfigError);
}

}  // namespace
}  // namespace saferpath::octomap_memory
