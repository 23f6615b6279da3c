// Known-answer tests of the TSM stages compiled in directly: the signed distance score
// against a brute-force Euclidean distance transform, the score field's bilinear look-up and
// exact gradient, and the classifier and refinement on hand-made inputs.
#include "tsm_score_field.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "free_space_classifier.h"
#include "free_space_refinement.h"
#include "cpu_features.h"
#include "saferpath/camera_model.h"
#include "score_lookup.h"
#include "signed_score.h"
#include "tsm_parameters.h"

namespace saferpath::tsm {
namespace {

// Distance from each pixel to the nearest pixel centre of the other region, by brute force.
cv::Mat brute_force_distance(const cv::Mat& free_mask) {
  cv::Mat out(free_mask.size(), CV_64FC1);
  for (int r = 0; r < free_mask.rows; ++r)
    for (int c = 0; c < free_mask.cols; ++c) {
      const bool free = free_mask.at<unsigned char>(r, c) != 0;
      double best = std::numeric_limits<double>::infinity();
      for (int rr = 0; rr < free_mask.rows; ++rr)
        for (int cc = 0; cc < free_mask.cols; ++cc)
          if ((free_mask.at<unsigned char>(rr, cc) != 0) != free) best = std::min(best, std::hypot(rr - r, cc - c));
      out.at<double>(r, c) = best;
    }
  return out;
}

TEST(TsmSignedScore, DistancesMatchBruteForceEuclideanTransform) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const int rows = 7 + trial % 9, cols = 9 + trial % 7;
    cv::Mat free_mask(rows, cols, CV_8UC1);
    std::bernoulli_distribution obstacle(0.15 + 0.03 * trial);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) free_mask.at<unsigned char>(r, c) = obstacle(rng) ? 0 : 255;
    free_mask.at<unsigned char>(0, 0) = 0;
    free_mask.at<unsigned char>(rows - 1, cols - 1) = 255;
    const cv::Mat expected = brute_force_distance(free_mask);

    ScoreSettings settings = score_defaults();
    settings.normalisation = ScoreSettings::Normalisation::kFixedScale;
    settings.distance_scale = 1000.0;  // no clipping: score * 1000 = signed distance - offset
    SignedScore signed_score(settings);
    cv::Mat score;
    signed_score.compute(free_mask, score);
    double largest = 0.0;
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        const bool free = free_mask.at<unsigned char>(r, c) != 0;
        const double d = expected.at<double>(r, c);
        const cv::Mat& dt = free ? signed_score.free_distance() : signed_score.obstacle_distance();
        EXPECT_NEAR(dt.at<float>(r, c), d, 1e-4) << trial << " " << r << "," << c;
        EXPECT_NEAR(score.at<float>(r, c) * 1000.0, free ? 0.5 - d : d - 0.5, 1e-3);
        largest = std::max(largest, d - 0.5);
      }
    // Per-frame maximum (official): the largest |score| is exactly 1.
    SignedScore frame_max(score_defaults());
    frame_max.compute(free_mask, score);
    double lo = 0, hi = 0;
    cv::minMaxLoc(score, &lo, &hi);
    EXPECT_NEAR(std::max(-lo, hi), 1.0, 1e-6);
    EXPECT_NEAR(score.at<float>(0, 0), (expected.at<double>(0, 0) - 0.5) / largest, 1e-5);
  }
}

// The distance transforms are computed on each region's bounding box only; they must equal
// OpenCV's on the whole image bit for bit, and the score the straightforward two-pass formula.
TEST(TsmSignedScore, BoundingBoxTransformsEqualWholeImageTransforms) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    const int rows = 12 + trial % 37, cols = 10 + (trial * 7) % 41;
    cv::Mat free_mask(rows, cols, CV_8UC1, cv::Scalar(trial % 2 ? 255 : 0));
    // A few rectangles of the other region, sometimes touching the borders.
    std::uniform_int_distribution<int> rr(-3, rows), cc(-3, cols), size(1, 12);
    for (int k = 1 + trial % 4; k > 0; --k) {
      const cv::Rect box = cv::Rect(cc(rng), rr(rng), size(rng), size(rng)) & cv::Rect(0, 0, cols, rows);
      free_mask(box).setTo(trial % 2 ? 0 : 255);
    }
    if (trial % 3 == 0) free_mask.row(rows - 1).setTo(255);
    const int free_count = cv::countNonZero(free_mask);
    if (free_count == 0 || free_count == rows * cols) continue;
    for (const auto normalisation :
         {ScoreSettings::Normalisation::kFrameMax, ScoreSettings::Normalisation::kFixedScale}) {
      ScoreSettings settings = score_defaults();
      settings.normalisation = normalisation;
      SignedScore signed_score(settings);
      cv::Mat score;
      signed_score.compute(free_mask, score);
      cv::Mat obstacle_mask, d_obstacle, d_free;
      cv::compare(free_mask, 0, obstacle_mask, cv::CMP_EQ);
      cv::distanceTransform(obstacle_mask, d_obstacle, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
      cv::distanceTransform(free_mask, d_free, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
      ASSERT_EQ(cv::countNonZero(d_obstacle != signed_score.obstacle_distance()), 0) << trial;
      ASSERT_EQ(cv::countNonZero(d_free != signed_score.free_distance()), 0) << trial;
      const float offset = static_cast<float>(settings.boundary_offset);
      cv::Mat raw(rows, cols, CV_32FC1);
      float largest = 0.0f;
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
          const float v =
              free_mask.at<unsigned char>(r, c) ? offset - d_free.at<float>(r, c) : d_obstacle.at<float>(r, c) - offset;
          raw.at<float>(r, c) = v;
          largest = std::max(largest, std::abs(v));
        }
      const float scale = normalisation == ScoreSettings::Normalisation::kFrameMax
                              ? largest
                              : static_cast<float>(settings.distance_scale);
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
          ASSERT_EQ(score.at<float>(r, c), std::clamp(raw.at<float>(r, c) * (1.0f / scale), -1.0f, 1.0f))
              << trial << " " << r << "," << c;
    }
  }
}

TEST(TsmSignedScore, OneRegionOnlyAndFixedScaleClipping) {
  SignedScore s(score_defaults());
  cv::Mat score;
  s.compute(cv::Mat(5, 6, CV_8UC1, cv::Scalar(255)), score);
  EXPECT_EQ(cv::countNonZero(score != -1.0f), 0);
  s.compute(cv::Mat(5, 6, CV_8UC1, cv::Scalar(0)), score);
  EXPECT_EQ(cv::countNonZero(score != 1.0f), 0);

  ScoreSettings fixed = score_defaults();
  fixed.normalisation = ScoreSettings::Normalisation::kFixedScale;
  fixed.distance_scale = 4.0;
  fixed.boundary_offset = 0.0;  // the official distances
  cv::Mat half(1, 20, CV_8UC1, cv::Scalar(255));
  half.colRange(10, 20).setTo(0);  // obstacle on the right
  SignedScore(fixed).compute(half, score);
  EXPECT_FLOAT_EQ(score.at<float>(0, 9), -0.25f);  // free, 1 px from the obstacle
  EXPECT_FLOAT_EQ(score.at<float>(0, 10), 0.25f);  // obstacle, 1 px from free space
  EXPECT_FLOAT_EQ(score.at<float>(0, 12), 0.75f);
  EXPECT_FLOAT_EQ(score.at<float>(0, 19), 1.0f);   // 10 px: clipped
  EXPECT_FLOAT_EQ(score.at<float>(0, 0), -1.0f);
}

CameraModel distorted_camera() {
  CameraModel::Intrinsics k{58.3434, 58.3434, 48.4914, 47.4069, {-0.043, 0.042, 0.0007, -0.0016, 0.001}, 96, 96};
  return CameraModel(k, CameraModel::Mount{0.40, 0.08, -0.02, 0.1745});
}

// A smooth, non-linear score image: s(u, v) = 0.8 sin(0.11 u + 0.05 v) cos(0.07 v).
cv::Mat smooth_image(int width, int height) {
  cv::Mat img(height, width, CV_32FC1);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
      img.at<float>(v, u) = static_cast<float>(0.8 * std::sin(0.11 * u + 0.05 * v) * std::cos(0.07 * v));
  return img;
}

double manual_bilinear(const cv::Mat& img, double u, double v) {
  const int u0 = static_cast<int>(std::floor(u)), v0 = static_cast<int>(std::floor(v));
  const double a = u - u0, b = v - v0;
  auto at = [&](int r, int c) { return static_cast<double>(img.at<float>(r, c)); };
  return (1 - a) * (1 - b) * at(v0, u0) + a * (1 - b) * at(v0, u0 + 1) + (1 - a) * b * at(v0 + 1, u0) +
         a * b * at(v0 + 1, u0 + 1);
}

TEST(TsmScoreField, BilinearLookUpAtTheProjectedPixel) {
  const CameraModel cam = distorted_camera();
  const cv::Mat img = smooth_image(96, 96);
  const TsmScoreField field(img, cam, ViewPolicy{}, "test");
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> fwd(0.7, 5.0), lat(-2.0, 2.0);
  int checked = 0;
  for (int i = 0; i < 2000 && checked < 300; ++i) {
    const Point2 g{fwd(rng), lat(rng)};
    const auto px = cam.project_ground(g);
    if (!cam.is_visible(g) || px->u < 0 || px->v < 0 || px->u > 95 || px->v > 95) continue;
    EXPECT_NEAR(field.score(g), manual_bilinear(img, px->u, px->v), 1e-6) << g.x << " " << g.y;
    EXPECT_TRUE(field.is_observed(g));
    ++checked;
  }
  EXPECT_EQ(checked, 300);
  // At a pixel centre the look-up returns that pixel exactly.
  const Point2 at_centre = *cam.backproject({30.0, 70.0});
  EXPECT_NEAR(field.score(at_centre), img.at<float>(70, 30), 1e-6);
}

TEST(TsmScoreField, ExactGradientMatchesFiniteDifferences) {
  const CameraModel cam = distorted_camera();
  const cv::Mat img = smooth_image(96, 96);
  const TsmScoreField field(img, cam, ViewPolicy{}, "test");
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> fwd(0.7, 5.0), lat(-2.0, 2.0);
  const double h = 1e-7;
  int checked = 0;
  for (int i = 0; i < 5000 && checked < 300; ++i) {
    const Point2 g{fwd(rng), lat(rng)};
    const auto px = cam.project_ground(g);
    if (!cam.is_visible(g) || px->u < 0.5 || px->v < 0.5 || px->u > 94.5 || px->v > 94.5) continue;
    // Stay away from pixel-grid lines, where the bilinear gradient jumps.
    const double fu = px->u - std::floor(px->u), fv = px->v - std::floor(px->v);
    if (fu < 0.02 || fu > 0.98 || fv < 0.02 || fv > 0.98) continue;
    double s = 0;
    Point2 grad;
    field.score_with_gradient(&g, 1, &s, &grad);
    EXPECT_NEAR(s, field.score(g), 1e-8);  // two computation orders of the same projection
    const double fx = (field.score({g.x + h, g.y}) - field.score({g.x - h, g.y})) / (2 * h);
    const double fy = (field.score({g.x, g.y + h}) - field.score({g.x, g.y - h})) / (2 * h);
    const double tol = 1e-4 * (1.0 + std::abs(fx) + std::abs(fy));
    EXPECT_NEAR(grad.x, fx, tol) << g.x << " " << g.y;
    EXPECT_NEAR(grad.y, fy, tol) << g.x << " " << g.y;
    ++checked;
  }
  EXPECT_EQ(checked, 300);
}

// The batch look-up (vectorised where the CPU can) gives bit for bit the scores
// of the portable path, which a one-point call takes.
TEST(TsmScoreField, BatchLookUpEqualsOnePointLookUps) {
  const CameraModel cam = distorted_camera();
  const cv::Mat img = smooth_image(96, 96);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> fwd(-1.0, 8.0), lat(-4.0, 4.0);
  std::vector<Point2> points(1027);  // not a multiple of 4
  for (Point2& p : points) p = {fwd(rng), lat(rng)};
  points[3] = {std::nan(""), 0.5};
  points[10] = {1.0, INFINITY};
  points[11] = {-INFINITY, 0.0};
  points[12] = {0.1, 0.0};  // below the image
  for (const ViewPolicy& policy : {ViewPolicy{}, ViewPolicy{0.3, false}}) {
    const TsmScoreField field(img, cam, policy, "test");
    std::vector<double> batch(points.size());
    field.score(points.data(), points.size(), batch.data());
    for (std::size_t i = 0; i < points.size(); ++i) {
      double one = 0.0;
      field.score(&points[i], 1, &one);
      ASSERT_EQ(std::memcmp(&one, &batch[i], sizeof one), 0) << i << ": " << one << " vs " << batch[i];
    }
  }
}

#if defined(__x86_64__) || defined(__i386__)
// Each vectorised look-up this CPU has gives bit for bit the portable scores, for every point
// it scores (near floor, below and beside the image, behind the camera, non-finite), with
// either view policy, on an image with a padded row stride.
TEST(TsmScoreField, EveryInstructionSetGivesThePortableScoresBitForBit) {
  const CameraModel cam = distorted_camera();
  cv::Mat padded(96, 100, CV_32FC1, cv::Scalar(7.0f));
  smooth_image(96, 96).copyTo(padded(cv::Rect(0, 0, 96, 96)));
  const cv::Mat img = padded(cv::Rect(0, 0, 96, 96));
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> fwd(-1.0, 8.0), lat(-4.0, 4.0);
  std::vector<Point2> points(1021);
  for (Point2& p : points) p = {fwd(rng), lat(rng)};
  points[1] = {std::nan(""), 0.5};
  points[6] = {1.0, -INFINITY};
  points[9] = {INFINITY, 0.0};
  points[13] = {0.1, 0.0};
  points[17] = {-0.1, 0.2};
  using Kernel = std::size_t (*)(const ScoreLookUp&, const double*, std::size_t, double*);
  std::vector<std::pair<const char*, Kernel>> kernels;
  if (simd::cpu_has_avx2()) kernels.push_back({"avx2", &score_avx2});
  if (simd::cpu_has_avx512f()) kernels.push_back({"avx512", &score_avx512});
  if (kernels.empty()) GTEST_SKIP() << "no vector instruction set on this CPU";
  for (const ViewPolicy& policy :
       {ViewPolicy{}, ViewPolicy{0.3, false, 0.0}, ViewPolicy{1.0, true, 0.2}, ViewPolicy{0.3, false, 0.0, std::optional<double>(-0.5)}}) {
    const TsmScoreField field(img, cam, policy, "test");
    std::vector<double> portable(points.size());
    score_portable(field.look_up(), &points[0].x, points.size(), portable.data());
    for (const auto& [name, kernel] : kernels) {
      std::vector<double> vector(points.size(), -99.0);
      const std::size_t done = kernel(field.look_up(), &points[0].x, points.size(), vector.data());
      ASSERT_GT(done, points.size() - 8) << name;
      for (std::size_t i = 0; i < done; ++i)
        ASSERT_EQ(std::memcmp(&portable[i], &vector[i], sizeof(double)), 0)
            << name << " point " << i << ": " << portable[i] << " vs " << vector[i];
      for (std::size_t i = done; i < points.size(); ++i) EXPECT_EQ(vector[i], -99.0) << name;  // not written
    }
  }
}
#endif

// The batch visibility is is_observed() point by point, which is the camera's is_visible()
// (an independent statement through CameraModel's own projection), in every instruction set.
TEST(TsmScoreField, BatchVisibilityIsTheCamerasVisibilityPointByPoint) {
  const CameraModel cam = distorted_camera();
  const TsmScoreField field(smooth_image(96, 96), cam, ViewPolicy{}, "test");
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> fwd(-1.0, 8.0), lat(-4.0, 4.0);
  std::vector<Point2> points(1021);
  for (Point2& p : points) p = {fwd(rng), lat(rng)};
  points[1] = {std::nan(""), 0.5};
  points[6] = {1.0, -INFINITY};
  points[9] = {INFINITY, 0.0};
  std::vector<unsigned char> batch(points.size(), 7);
  field.observed(points.data(), points.size(), batch.data());
  std::size_t visible = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool expected = is_finite(points[i]) && cam.is_visible(points[i]);
    ASSERT_EQ(field.is_observed(points[i]), expected) << i << ": " << points[i].x << ", " << points[i].y;
    ASSERT_EQ(batch[i], expected ? 1 : 0) << i;
    visible += expected ? 1 : 0;
  }
  EXPECT_GT(visible, 50u);
  EXPECT_LT(visible, points.size() - 50);
#if defined(__x86_64__) || defined(__i386__)
  std::vector<double> portable(points.size());
  observed_portable(field.look_up(), &points[0].x, points.size(), portable.data());
  using Kernel = std::size_t (*)(const ScoreLookUp&, const double*, std::size_t, double*);
  std::vector<std::pair<const char*, Kernel>> kernels;
  if (simd::cpu_has_avx2()) kernels.push_back({"avx2", &observed_avx2});
  if (simd::cpu_has_avx512f()) kernels.push_back({"avx512", &observed_avx512});
  for (const auto& [name, kernel] : kernels) {
    std::vector<double> vector(points.size(), -99.0);
    const std::size_t done = kernel(field.look_up(), &points[0].x, points.size(), vector.data());
    ASSERT_GT(done, points.size() - 8) << name;
    for (std::size_t i = 0; i < done; ++i) ASSERT_EQ(vector[i], portable[i]) << name << " point " << i;
    for (std::size_t i = done; i < points.size(); ++i) EXPECT_EQ(vector[i], -99.0) << name;
  }
#endif
}

TEST(TsmScoreField, NearFloorReadsTheSameLateralOffsetAtTheNearestVisibleDistance) {
  // Bottom row: -0.7 left of column 53, +0.5 from it. The nearest floor seen is at
  // x0 = h fy / (95 - cy) = 0.5 * 91.1 / 46.5 = 0.9796 m.
  CameraModel::Intrinsics k{51.3, 91.1, 48.3, 48.5, {}, 96, 96};
  const CameraModel cam(k, CameraModel::Mount{0.5, 0.0, 0.0, 0.0});
  cv::Mat img(96, 96, CV_32FC1, cv::Scalar(0.0f));
  img(cv::Rect(0, 90, 53, 6)).setTo(-0.7f);
  img(cv::Rect(53, 90, 43, 6)).setTo(0.5f);
  const TsmScoreField field(img, cam, ViewPolicy{1.0, true}, "near");
  // (0.3, -0.05): along its camera ray it would read column 48.3 + 51.3 * 0.05 / 0.3 = 56.9
  // (+0.5); at the same lateral offset at x0 it reads column 48.3 + 51.3 * 0.05 / 0.9796 = 50.9.
  EXPECT_NEAR(field.score({0.3, -0.05}), -0.7, 1e-6);
  EXPECT_NEAR(field.score({0.3, -0.05}), field.score({0.9797, -0.05}), 1e-6);
  // Beside the robot, still within the view at x0: the same rule; far beside: out of view.
  EXPECT_NEAR(field.score({0.1, -0.4}), 0.5, 1e-6);
  EXPECT_DOUBLE_EQ(field.score({0.1, -3.0}), 1.0);
  // Its gradient does not change with x there.
  double s = 0;
  Point2 g{9, 9};
  const Point2 q{0.5, -0.05};
  field.score_with_gradient(&q, 1, &s, &g);
  EXPECT_DOUBLE_EQ(g.x, 0.0);
  EXPECT_NEAR(s, -0.7, 1e-6);
}

TEST(TsmScoreField, FloorUnderTheRobotFollowsTheNearFloorRuleOnlyWithinItsFootprint) {
  CameraModel::Intrinsics k{51.3, 91.1, 48.3, 48.5, {}, 96, 96};
  const CameraModel cam(k, CameraModel::Mount{0.5, 0.0, 0.0, 0.0});
  cv::Mat img(96, 96, CV_32FC1, cv::Scalar(0.0f));
  img(cv::Rect(0, 90, 96, 6)).setTo(-0.6f);
  ViewPolicy under{1.0, true, 0.15};
  const TsmScoreField with(img, cam, under, "under");
  const TsmScoreField without(img, cam, ViewPolicy{1.0, true}, "camera plane");
  // Beside the robot, behind the camera plane but over its footprint: the robot stands there.
  for (const Point2 p : {Point2{-0.02, 0.15}, Point2{-0.149, -0.1}}) {
    EXPECT_NEAR(with.score(p), -0.6, 1e-6) << p.x;
    EXPECT_DOUBLE_EQ(without.score(p), 1.0) << p.x;  // behind the camera: out of view
    double batch = 0;
    with.score(&p, 1, &batch);
    EXPECT_EQ(batch, with.score(p));  // the batched path applies the same rule
  }
  // Farther back than the footprint: out of view either way.
  EXPECT_DOUBLE_EQ(with.score({-0.16, 0.0}), 1.0);
}

TEST(TsmScoreField, BlindZonePolicyScoresOnlyTheFloorBelowTheImage) {
  // The official TurtleBot3 camera, level, 0.5 m high: the bottom row's centre sees the floor
  // 0.5 / tan(atan(47.5 / 91.1)) = 0.9589 m ahead (its far end, the corners, 0.9796 m).
  CameraModel::Intrinsics k{51.3, 91.1, 48.3, 48.5, {}, 96, 96};
  const CameraModel cam(k, CameraModel::Mount{0.5, 0.0, 0.0, 0.0});
  EXPECT_NEAR(cam.nearest_visible_floor(), 0.9796, 1e-3);
  cv::Mat img(96, 96, CV_32FC1, cv::Scalar(0.2f));
  ViewPolicy occupied{-1.0, false};
  occupied.below_view_value = 1.0;
  ViewPolicy free_blind{1.0, false};
  free_blind.below_view_value = -1.0;
  const TsmScoreField a(img, cam, occupied, "blind occupied"), b(img, cam, free_blind, "blind free");
  const Point2 blind{0.5, 0.0}, behind{-2.0, 0.0}, beside{2.0, 10.0}, seen{2.0, 0.0};
  EXPECT_DOUBLE_EQ(a.score(blind), 1.0);
  EXPECT_DOUBLE_EQ(b.score(blind), -1.0);
  EXPECT_DOUBLE_EQ(a.score(behind), -1.0);  // not below the image: out_of_view's value
  EXPECT_DOUBLE_EQ(b.score(beside), 1.0);
  EXPECT_NEAR(a.score(seen), 0.2, 1e-6);
  for (const Point2 p : {blind, behind, beside, seen}) {
    double batch = 0;
    a.score(&p, 1, &batch);
    EXPECT_EQ(batch, a.score(p));  // the batch look-up applies the same policy
  }
  // Unset: the blind zone follows out_of_view_value.
  EXPECT_DOUBLE_EQ(TsmScoreField(img, cam, ViewPolicy{0.4, false}, "x").score(blind), 0.4);
}

TEST(TsmScoreField, OutOfViewPolicyAndNonFinitePoints) {
  CameraModel::Intrinsics k{51.3, 91.1, 48.3, 48.5, {}, 96, 96};
  const CameraModel cam(k, CameraModel::Mount{0.5, 0.0, 0.0, 0.0});
  cv::Mat img(96, 96, CV_32FC1, cv::Scalar(0.2f));
  img.row(95).setTo(-0.7f);
  const TsmScoreField strict(img, cam, ViewPolicy{0.4, false}, "strict");
  const TsmScoreField lenient(img, cam, ViewPolicy{-1.0, true}, "lenient");
  const Point2 behind{-2.0, 0.0}, beside{2.0, 10.0}, near_floor{0.3, 0.0}, seen{2.0, 0.0};
  for (const Point2 p : {behind, beside, near_floor}) {
    EXPECT_FALSE(strict.is_observed(p));
    EXPECT_DOUBLE_EQ(strict.score(p), 0.4);
  }
  EXPECT_DOUBLE_EQ(lenient.score(behind), -1.0);
  EXPECT_DOUBLE_EQ(lenient.score(beside), -1.0);
  EXPECT_NEAR(lenient.score(near_floor), -0.7, 1e-3);  // the floor where the bottom row sees it
  EXPECT_TRUE(strict.is_observed(seen));
  EXPECT_NEAR(strict.score(seen), 0.2, 1e-6);
  const double nan = std::nan("");
  EXPECT_DOUBLE_EQ(lenient.score({nan, 1.0}), 1.0);
  EXPECT_FALSE(lenient.is_observed({nan, 1.0}));
  Point2 grad{5, 5};
  double s = 0;
  const Point2 infinite{INFINITY, 0.0};
  lenient.score_with_gradient(&infinite, 1, &s, &grad);
  EXPECT_DOUBLE_EQ(s, 1.0);
  EXPECT_DOUBLE_EQ(grad.x, 0.0);
  EXPECT_DOUBLE_EQ(grad.y, 0.0);
  EXPECT_THROW(TsmScoreField(cv::Mat(48, 48, CV_32FC1), cam, ViewPolicy{}, "bad"), std::invalid_argument);
}

TEST(TsmClassifier, FloorRampIsFreeFlatFrameIsObstacle) {
  // Disparity growing linearly toward the bottom (a floor) in the lower half, flat above.
  cv::Mat d(40, 30, CV_32FC1);
  for (int r = 0; r < 40; ++r) d.row(r).setTo(r < 20 ? 0.0f : (r - 20) / 19.0f);
  FreeSpaceClassifier classifier{classifier_defaults()};
  cv::Mat free_mask;
  classifier.classify(d, free_mask);
  EXPECT_EQ(cv::countNonZero(free_mask.rowRange(25, 40)), 15 * 30);  // floor (borders included)
  EXPECT_EQ(cv::countNonZero(free_mask.rowRange(0, 15)), 0);        // flat: obstacle

  // Constant depth: obstacle except the forced bottom row; the official rule (min_gradient 0)
  // makes everything free. No NaN either way.
  const cv::Mat flat(40, 30, CV_32FC1, cv::Scalar(0.5f));
  classifier.classify(flat, free_mask);
  EXPECT_EQ(cv::countNonZero(free_mask), 30);
  EXPECT_EQ(cv::countNonZero(free_mask.row(39)), 30);
  ClassifierSettings official = classifier_defaults();
  official.min_gradient = 0.0;
  FreeSpaceClassifier(official).classify(flat, free_mask);
  EXPECT_EQ(cv::countNonZero(free_mask), 40 * 30);
  // NaN and infinite inputs are sanitised.
  cv::Mat bad = d.clone();
  bad.at<float>(30, 10) = std::numeric_limits<float>::quiet_NaN();
  bad.at<float>(31, 11) = std::numeric_limits<float>::infinity();
  classifier.classify(bad, free_mask);
  EXPECT_EQ(cv::countNonZero(classifier.vertical_gradient() != classifier.vertical_gradient()), 0);
}

TEST(TsmRefinement, CutOffFreeSpaceAndSpecksAreRemoved) {
  cv::Mat d(40, 30, CV_32FC1, cv::Scalar(0.0f));  // flat input: no gradients to analyse
  FreeSpaceClassifier classifier{classifier_defaults()};
  cv::Mat mask;
  classifier.classify(d, mask);
  mask.setTo(0);
  mask.rowRange(20, 40).setTo(255);    // floor connected to the bottom
  mask(cv::Rect(5, 3, 6, 6)).setTo(255);  // an island far up: not reachable from the robot
  mask.at<unsigned char>(30, 15) = 0;  // a one-pixel obstacle speck in the floor
  mask(cv::Rect(20, 25, 8, 8)).setTo(0);  // a real obstacle (64 px)
  RefinementSettings settings = refinement_defaults();
  settings.min_obstacle_fraction = 10.0 / (40 * 30);  // specks below 10 px
  FreeSpaceRefinement refinement(settings);
  refinement.refine(classifier, mask);
  EXPECT_EQ(cv::countNonZero(mask(cv::Rect(5, 3, 6, 6))), 0);
  EXPECT_EQ(mask.at<unsigned char>(30, 15), 255);
  EXPECT_EQ(cv::countNonZero(mask(cv::Rect(20, 25, 8, 8))), 0);
  EXPECT_EQ(cv::countNonZero(mask), 20 * 30 - 64);
}

}  // namespace
}  // namespace saferpath::tsm
