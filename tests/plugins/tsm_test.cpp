// Known-answer tests of the `tsm` mapper on synthetic disparity images (floor + boxes + a far
// wall rendered from the camera geometry), loaded from the build's plugin folder with its
// `sim_depth` sub-plugin.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <opencv2/imgproc.hpp>

#include "saferpath/traversability_mapper.h"
#include "tsm_test_support.h"

namespace saferpath {
namespace {

class Tsm : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new PluginRegistry(Logger(LogLevel::kOff));
    registry_->load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
  }
  static void TearDownTestSuite() { delete registry_; }
  void SetUp() override { robot_.camera = test::scene_camera(); }

  std::unique_ptr<TraversabilityMapper> make(const std::string& yaml, std::uint64_t seed = 7) {
    return test::make_plugin<TraversabilityMapper>(*registry_, robot_, yaml, seed);
  }
  static Observation observe(const test::RenderedScene& scene) {
    Observation o;
    o.depth = scene.depth;
    o.rgb = cv::Mat(scene.depth.size(), CV_8UC3, cv::Scalar::all(0));
    return o;
  }
  // Ground-truth distance (pixels) of every pixel to the floor/non-floor boundary.
  static cv::Mat boundary_distance(const cv::Mat& floor) {
    cv::Mat inside, outside;
    cv::distanceTransform(floor, inside, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    cv::distanceTransform(255 - floor, outside, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    return inside + outside;
  }

  static PluginRegistry* registry_;
  RobotDescription robot_;
};
PluginRegistry* Tsm::registry_ = nullptr;

TEST_F(Tsm, ObstaclesPositiveFloorNegativeBoundaryNearZero) {
  const test::RenderedScene scene = test::render(robot_.camera, test::box_scene());
  auto tsm = make("tsm");
  const auto field = tsm->map(observe(scene));
  const cv::Mat score = field->image();
  ASSERT_EQ(score.size(), cv::Size(96, 96));
  const cv::Mat distance = boundary_distance(scene.floor);
  int far_pixels = 0, far_right = 0;
  for (int r = 0; r < 95; ++r)
    for (int c = 0; c < 96; ++c) {
      if (distance.at<float>(r, c) < 3.0f) continue;
      ++far_pixels;
      const bool floor = scene.floor.at<unsigned char>(r, c) != 0;
      far_right += floor ? score.at<float>(r, c) < 0 : score.at<float>(r, c) > 0;
    }
  EXPECT_GE(far_right, 0.98 * far_pixels) << far_right << " / " << far_pixels;
  // The box centre and the wall are obstacle, the floor in front of the box is free.
  EXPECT_GT(score.at<float>(50, 47), 0.0f);
  EXPECT_GT(score.at<float>(10, 47), 0.5f);
  EXPECT_LT(score.at<float>(75, 47), 0.0f);
  // Boundary: along the centre column the score crosses 0 within 2 px of the box's bottom edge.
  int truth = -1, crossing = -1;
  for (int r = 94; r > 0 && truth < 0; --r)
    if (!scene.floor.at<unsigned char>(r, 47)) truth = r;
  for (int r = 94; r > 0 && crossing < 0; --r)
    if (score.at<float>(r, 47) > 0) crossing = r;
  EXPECT_NEAR(crossing, truth, 2) << "truth row " << truth;
  double lo = 0, hi = 0;
  cv::minMaxLoc(score, &lo, &hi);
  EXPECT_NEAR(std::max(-lo, hi), 1.0, 1e-6);  // per-frame maximum
}

TEST_F(Tsm, KnownGroundPointsProjectToTheRightPixelAndScore) {
  const test::RenderedScene scene = test::render(robot_.camera, test::box_scene());
  const auto field = make("tsm")->map(observe(scene));
  const cv::Mat score = field->image();
  const double fy = 58.3434, cy = 47.5, h = 0.40, x_off = 0.08, pitch = 0.1745;
  // Straight ahead at distance x the floor is seen at v = cy + fy tan(atan(h / (x - x_off)) - pitch).
  for (const double x : {0.9, 1.1, 1.4}) {
    const auto px = robot_.camera.project_ground({x, 0.0});
    ASSERT_TRUE(px);
    EXPECT_NEAR(px->v, cy + fy * std::tan(std::atan(h / (x - x_off)) - pitch), 1e-9);
    EXPECT_NEAR(px->u, 47.5, 1e-9);
    const int r = static_cast<int>(std::floor(px->v)), c = 47;
    const double b = px->v - r;
    const double expected = 0.5 * ((1 - b) * score.at<float>(r, c) + b * score.at<float>(r + 1, c)) +
                            0.5 * ((1 - b) * score.at<float>(r, c + 1) + b * score.at<float>(r + 1, c + 1));
    EXPECT_NEAR(field->score({x, 0.0}), expected, 1e-6) << x;
    EXPECT_TRUE(field->is_observed({x, 0.0}));
  }
  EXPECT_LT(field->score({0.9, 0.0}), 0.0);   // floor in front of the box
  EXPECT_GT(field->score({1.4, 0.0}), 0.0);   // under the box: its face hides that floor
  EXPECT_LT(field->score({1.4, 0.8}), 0.0);   // beside the box
  EXPECT_GT(field->score({7.0, 0.0}), 0.0);   // beyond the wall
}

TEST_F(Tsm, OutOfViewPolicyIsConfigurable) {
  const test::RenderedScene scene = test::render(robot_.camera, test::box_scene());
  const Observation o = observe(scene);
  const Point2 behind{-1.0, 0.0}, beside{1.0, 5.0}, near_floor{0.25, 0.0};
  const auto strict = make("tsm")->map(o);
  EXPECT_DOUBLE_EQ(strict->score(behind), 1.0);  // default: obstacle
  EXPECT_DOUBLE_EQ(strict->score(beside), 1.0);
  EXPECT_FALSE(strict->is_observed(behind));
  EXPECT_FALSE(strict->is_observed(near_floor));
  EXPECT_LT(strict->score(near_floor), 0.0);  // below the image: the forced-free bottom row
  // Beside the robot, below the image and outside it laterally: still the near floor.
  EXPECT_LT(strict->score({0.15, 0.25}), 0.0);
  EXPECT_LT(strict->score({0.15, -0.25}), 0.0);
  const auto free_view = make("{plugin: tsm, out_of_view: free, below_view: out_of_view}")->map(o);
  EXPECT_DOUBLE_EQ(free_view->score(behind), -1.0);
  EXPECT_DOUBLE_EQ(free_view->score(near_floor), -1.0);
  const auto valued = make("{plugin: tsm, out_of_view: value, out_of_view_value: 0.25, below_view: out_of_view}")->map(o);
  EXPECT_DOUBLE_EQ(valued->score(beside), 0.25);
  EXPECT_DOUBLE_EQ(valued->score(near_floor), 0.25);
}

TEST_F(Tsm, LargerMapResizesTheCameraAndFixedScaleNormalises) {
  const test::RenderedScene scene = test::render(robot_.camera, test::box_scene());
  const auto small = make("tsm")->map(observe(scene));
  const auto big = make("{plugin: tsm, map_width: 192, map_height: 192, normalisation: fixed_scale, distance_scale: 10}")
                       ->map(observe(scene));
  EXPECT_EQ(big->image().size(), cv::Size(192, 192));
  EXPECT_EQ(big->describe(), "tsm 192x192");
  for (const Point2 p : {Point2{0.9, 0.0}, Point2{1.4, 0.0}, Point2{1.4, 0.8}, Point2{3.0, -1.0}})
    EXPECT_EQ(small->score(p) > 0, big->score(p) > 0) << p.x << " " << p.y;
  // Fixed scale: the floor in front of the box is within 10 px of obstacles somewhere, so
  // its magnitude is below 1; the far wall top is clipped to exactly +1.
  EXPECT_DOUBLE_EQ(big->image().at<float>(0, 96), 1.0f);
}

TEST_F(Tsm, DegenerateInputsGiveNoNaN) {
  const float inf = std::numeric_limits<float>::infinity();
  auto tsm = make("tsm");
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> fwd(-1.0, 6.0), lat(-3.0, 3.0);
  std::vector<Point2> points(500);
  for (Point2& p : points) p = {fwd(rng), lat(rng)};
  std::vector<double> scores(points.size());
  std::vector<Point2> grads(points.size());
  for (const float value : {2.0f, inf, 0.0f, std::numeric_limits<float>::quiet_NaN()}) {
    test::RenderedScene flat{cv::Mat(96, 96, CV_32FC1, cv::Scalar(value)), cv::Mat()};
    const auto field = tsm->map(observe(flat));
    const cv::Mat img = field->image();
    EXPECT_EQ(cv::countNonZero(img != img), 0) << value;
    double lo = 0, hi = 0;
    cv::minMaxLoc(img, &lo, &hi);
    EXPECT_GE(lo, -1.0);
    EXPECT_LE(hi, 1.0);
    field->score_with_gradient(points.data(), points.size(), scores.data(), grads.data());
    for (std::size_t i = 0; i < points.size(); ++i) {
      ASSERT_TRUE(std::isfinite(scores[i]) && std::isfinite(grads[i].x) && std::isfinite(grads[i].y));
      ASSERT_LE(std::abs(scores[i]), 1.0);
    }
    // A flat frame has no floor evidence: everything above the forced bottom row is obstacle.
    EXPECT_GT(img.at<float>(40, 40), 0.0f) << value;
  }
  // All free (min_gradient 0, the official rule, on a flat frame): -1 everywhere.
  const auto all_free = make("{plugin: tsm, min_gradient: 0}")->map(observe({cv::Mat(96, 96, CV_32FC1, cv::Scalar(1.0f)), {}}));
  EXPECT_EQ(cv::countNonZero(all_free->image() != -1.0f), 0);
  // No depth: the sub-plugin's error reaches the caller.
  Observation none;
  none.rgb = cv::Mat(96, 96, CV_8UC3, cv::Scalar::all(0));
  EXPECT_THROW(tsm->map(none), std::exception);
}

// Random scenes with noisy disparity: free-space IoU and pixel accuracy against the rendered
// ground truth, with and without the refinement.
struct Accuracy {
  double iou = 0.0, pixel = 0.0;
};

TEST_F(Tsm, RefinementImprovesFreeSpaceAccuracyOnNoisyImages) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> ahead(1.0, 3.5), side(-1.2, 1.2), size(0.2, 0.5), tall(0.1, 0.6);
  const int scenes = 20;
  std::vector<test::RenderedScene> truths;
  for (int i = 0; i < scenes; ++i) {
    test::Scene scene;
    scene.wall_x = 5.0 + 2.0 * (i % 3);
    const int boxes = 1 + i % 3;
    for (int b = 0; b < boxes; ++b) {
      const double x = ahead(rng), y = side(rng), l = size(rng), w = size(rng);
      scene.boxes.push_back({x, x + l, y - w / 2, y + w / 2, tall(rng)});
    }
    truths.push_back(test::render(robot_.camera, scene));
  }
  // Variants: no refinement, the full refinement, and the full one without each step.
  const std::vector<std::pair<std::string, std::string>> variants{
      {"unrefined", "refinement: {enabled: false}"},
      {"refined", "refinement: {}"},
      {"no side edges", "refinement: {side_edge_factor: 0}"},
      {"no jumps", "refinement: {jump_factor: 0}"},
      {"no connectivity", "refinement: {connect_to_bottom: false}"},
      {"no speck removal", "refinement: {min_obstacle_fraction: 0}"}};
  for (const double noise : {0.0, 0.01, 0.03}) {
    std::vector<Accuracy> results;
    for (const auto& [name, refinement] : variants) {
      auto tsm = make("{plugin: tsm, depth: {plugin: sim_depth, noise_stddev: " + std::to_string(noise) + "}, " +
                          refinement + "}",
                      5);
      Accuracy acc;
      for (const test::RenderedScene& truth : truths) {
        const cv::Mat free_mask = tsm->map(observe(truth))->image() < 0;
        acc.iou += test::iou(free_mask, truth.floor) / scenes;
        acc.pixel += static_cast<double>(cv::countNonZero(free_mask == truth.floor)) / free_mask.total() / scenes;
      }
      std::printf("[ tsm refinement ] noise %.2f  %-17s free-space IoU %.4f  pixel accuracy %.4f\n", noise,
                  name.c_str(), acc.iou, acc.pixel);
      results.push_back(acc);
    }
    const Accuracy& without = results[0];
    const Accuracy& with = results[1];
    EXPECT_GT(with.iou, without.iou + (noise > 0.02 ? 0.015 : 0.005)) << noise;
    EXPECT_GT(with.pixel, without.pixel) << noise;
  }
}

}  // namespace
}  // namespace saferpath
