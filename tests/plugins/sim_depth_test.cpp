// Known-answer tests of the `sim_depth` depth estimator, loaded from the build's plugin folder.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "saferpath/depth_estimator.h"
#include "tsm_test_support.h"

namespace saferpath {
namespace {

class SimDepth : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new PluginRegistry(Logger(LogLevel::kOff));
    registry_->load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
  }
  static void TearDownTestSuite() { delete registry_; }
  std::unique_ptr<DepthEstimator> make(const std::string& yaml, std::uint64_t seed = 7) {
    return test::make_plugin<DepthEstimator>(*registry_, robot_, yaml, seed);
  }
  static PluginRegistry* registry_;
  RobotDescription robot_;
};
PluginRegistry* SimDepth::registry_ = nullptr;

Observation with_depth(const cv::Mat& depth) {
  Observation o;
  o.depth = depth;
  o.rgb = cv::Mat(depth.size(), CV_8UC3, cv::Scalar::all(0));
  return o;
}

TEST_F(SimDepth, InverseDepthMinMaxNormalisedWithUnusableDepthCountedFar) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const cv::Mat depth = (cv::Mat_<float>(2, 4) << 1.0f, 2.0f, 4.0f, 0.5f, inf, 0.0f, -3.0f, nan);
  const cv::Mat out = make("{plugin: sim_depth, far_clip: 10}")->estimate(with_depth(depth));
  ASSERT_EQ(out.type(), CV_32FC1);
  ASSERT_EQ(out.size(), depth.size());
  // inverse: 1, 0.5, 0.25, 2, then 0.1 (far) four times; min 0.1, max 2.
  const auto expected = [](double inverse) { return (inverse - 0.1) / (2.0 - 0.1); };
  EXPECT_NEAR(out.at<float>(0, 0), expected(1.0), 1e-6);
  EXPECT_NEAR(out.at<float>(0, 1), expected(0.5), 1e-6);
  EXPECT_NEAR(out.at<float>(0, 2), expected(0.25), 1e-6);
  EXPECT_NEAR(out.at<float>(0, 3), 1.0, 1e-6);  // nearest
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(out.at<float>(1, c), 0.0, 1e-6) << c;  // far
  // Larger = nearer.
  EXPECT_GT(out.at<float>(0, 0), out.at<float>(0, 1));
  EXPECT_GT(out.at<float>(0, 1), out.at<float>(0, 2));
}

TEST_F(SimDepth, ClipRangeUsesTheSameScaleEveryFrame) {
  const cv::Mat depth = (cv::Mat_<float>(1, 4) << 0.01f, 1.0f, 2.0f, 50.0f);
  const cv::Mat out = make("{plugin: sim_depth, near_clip: 0.5, far_clip: 10, normalisation: clip_range}")
                          ->estimate(with_depth(depth));
  const auto expected = [](double z) { return (1.0 / z - 0.1) / (2.0 - 0.1); };
  EXPECT_NEAR(out.at<float>(0, 0), 1.0, 1e-6);  // clamped to near_clip
  EXPECT_NEAR(out.at<float>(0, 1), expected(1.0), 1e-6);
  EXPECT_NEAR(out.at<float>(0, 2), expected(2.0), 1e-6);
  EXPECT_NEAR(out.at<float>(0, 3), 0.0, 1e-6);  // beyond far_clip
}

TEST_F(SimDepth, OutputHasTheRgbSizeAndStaysInRangeWithNoiseAndBlur) {
  const test::RenderedScene scene = test::render(test::scene_camera(), test::box_scene());
  Observation o = with_depth(scene.depth);
  o.rgb = cv::Mat(192, 192, CV_8UC3, cv::Scalar::all(0));
  auto noisy = make("{plugin: sim_depth, noise_stddev: 0.1, blur_sigma: 1.5}", 3);
  const cv::Mat a = noisy->estimate(o);
  EXPECT_EQ(a.size(), cv::Size(192, 192));
  double lo = 0, hi = 0;
  cv::minMaxLoc(a, &lo, &hi);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_EQ(cv::countNonZero(a != a), 0);  // no NaN
  // Same seed, same noise; another seed, other noise; the noise has the configured spread.
  const cv::Mat b = make("{plugin: sim_depth, noise_stddev: 0.1, blur_sigma: 1.5}", 3)->estimate(o);
  const cv::Mat c = make("{plugin: sim_depth, noise_stddev: 0.1, blur_sigma: 1.5}", 4)->estimate(o);
  const cv::Mat clean = make("{plugin: sim_depth, blur_sigma: 1.5}")->estimate(o);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0);
  cv::Mat diff = a - clean, mid_mask = (clean > 0.3) & (clean < 0.7);  // away from the clipping
  cv::Scalar mean, stddev;
  cv::meanStdDev(diff, mean, stddev, mid_mask);
  EXPECT_NEAR(stddev[0], 0.1, 0.01);
  EXPECT_NEAR(mean[0], 0.0, 0.01);
}

TEST_F(SimDepth, ConstantDepthGivesZerosAndMissingDepthThrows) {
  const cv::Mat flat = make("sim_depth")->estimate(with_depth(cv::Mat(8, 8, CV_32FC1, cv::Scalar(3.0))));
  EXPECT_EQ(cv::countNonZero(flat), 0);
  Observation none;
  none.rgb = cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(0));
  EXPECT_THROW(make("sim_depth")->estimate(none), std::runtime_error);
  EXPECT_THROW(make("{plugin: sim_depth, near_clip: 5, far_clip: 1}"), std::exception);
}


// given_depth: the caller's own relative inverse depth, normalised, at the RGB size if any.
TEST_F(SimDepth, GivenDepthPassesTheCallersRelativeDepthOnNormalised) {
  Observation o;
  o.relative_depth = (cv::Mat_<double>(2, 3) << 2.0, 4.0, 6.0, 10.0, 2.0, 2.0);
  auto given = make("given_depth");
  cv::Mat out = given->estimate(o);  // no RGB image: its own size
  ASSERT_EQ(out.type(), CV_32FC1);
  ASSERT_EQ(out.size(), cv::Size(3, 2));
  EXPECT_FLOAT_EQ(out.at<float>(0, 0), 0.0f);   // (2 - 2) / 8
  EXPECT_FLOAT_EQ(out.at<float>(0, 1), 0.25f);  // (4 - 2) / 8
  EXPECT_FLOAT_EQ(out.at<float>(1, 0), 1.0f);
  o.rgb = cv::Mat(4, 6, CV_8UC3, cv::Scalar(0, 0, 0));  // with RGB: its size
  EXPECT_EQ(given->estimate(o).size(), cv::Size(6, 4));
  // none: already in [0, 1], or an error naming the range found.
  Observation unit;
  unit.relative_depth = (cv::Mat_<float>(1, 2) << 0.25f, 0.75f);
  EXPECT_FLOAT_EQ(make("{plugin: given_depth, normalisation: none}")->estimate(unit).at<float>(0, 1), 0.75f);
  unit.relative_depth.at<float>(0, 1) = 3.0f;
  EXPECT_THROW(make("{plugin: given_depth, normalisation: none}")->estimate(unit), std::runtime_error);
  // Missing, multi-channel or non-finite input is refused (the pipeline then stops for the frame).
  EXPECT_THROW(given->estimate(Observation{}), std::runtime_error);
  Observation bad;
  bad.relative_depth = cv::Mat(2, 2, CV_32FC1, cv::Scalar(std::nanf("")));
  EXPECT_THROW(given->estimate(bad), std::runtime_error);
  bad.relative_depth = cv::Mat(2, 2, CV_32FC3, cv::Scalar(1, 1, 1));
  EXPECT_THROW(given->estimate(bad), std::runtime_error);
}

}  // namespace
}  // namespace saferpath
