// Model inputs and outputs with known answers: image tensors, the context queue, action
// decoding, and Depth-Anything-V2's input-size rule.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/core.hpp>

#include "action_decoding.h"
#include "context_queue.h"
#include "image_tensor.h"
#include "network_input_size.h"

namespace saferpath::models {
namespace {

TEST(ImageTensor, PlanesAreImageNetNormalisedRgbChannelByChannel) {
  const cv::Mat rgb(4, 6, CV_8UC3, cv::Scalar(255, 0, 51));  // R, G, B
  const cv::Mat p = image_planes(rgb, {3, 2}, Resize::kArea);
  ASSERT_EQ(p.rows, 6);
  ASSERT_EQ(p.cols, 3);
  EXPECT_NEAR(p.at<float>(0, 0), (1.0 - 0.485) / 0.229, 1e-5);   // R plane
  EXPECT_NEAR(p.at<float>(2, 2), (0.0 - 0.456) / 0.224, 1e-5);   // G plane
  EXPECT_NEAR(p.at<float>(5, 1), (0.2 - 0.406) / 0.225, 1e-5);   // B plane
  EXPECT_THROW(image_planes(cv::Mat(), {3, 2}, Resize::kArea), std::invalid_argument);
  EXPECT_THROW(image_planes(cv::Mat(4, 4, CV_8UC1), {3, 2}, Resize::kArea), std::invalid_argument);
}

TEST(ImageTensor, AreaResizeAveragesBlocks) {
  cv::Mat rgb(2, 2, CV_8UC3, cv::Scalar(0, 0, 0));
  rgb.at<cv::Vec3b>(0, 0) = {200, 0, 0};  // one red pixel of four
  const cv::Mat p = image_planes(rgb, {1, 1}, Resize::kArea);
  EXPECT_NEAR(p.at<float>(0, 0), (50.0 / 255.0 - 0.485) / 0.229, 1e-5);
}

TEST(ImageTensor, StackKeepsTheOrderAlongChannels) {
  const cv::Mat a = image_planes(cv::Mat(2, 2, CV_8UC3, cv::Scalar(0, 0, 0)), {2, 2}, Resize::kArea);
  const cv::Mat b = image_planes(cv::Mat(2, 2, CV_8UC3, cv::Scalar(255, 255, 255)), {2, 2}, Resize::kArea);
  const cv::Mat blob = stack_planes({a, b});
  ASSERT_EQ(blob.dims, 4);
  EXPECT_EQ(blob.size[0], 1);
  EXPECT_EQ(blob.size[1], 6);
  EXPECT_EQ(blob.size[2], 2);
  EXPECT_EQ(blob.size[3], 2);
  const float* v = blob.ptr<float>();
  EXPECT_NEAR(v[0], -0.485 / 0.229, 1e-5);                  // a, R, (0, 0)
  EXPECT_NEAR(v[3 * 4 + 2 * 4], (1.0 - 0.406) / 0.225, 1e-5);  // b, B, (0, 0)
}

TEST(ContextQueue, FillsDropsTheOldestAndPrefersObservationHistory) {
  // Each "frame" is a 1x1 image whose red value identifies it; the tensor keeps that value.
  const auto frame = [](int id) { return cv::Mat(1, 1, CV_8UC3, cv::Scalar(id, 0, 0)); };
  const auto id_of = [](const cv::Mat& m) { return static_cast<int>(m.at<cv::Vec3b>(0, 0)[0]); };
  ContextQueue q(2, [](const cv::Mat& rgb) { return rgb.clone(); });
  Observation o;
  for (int id = 1; id <= 4; ++id) {
    o.rgb = frame(id);
    q.push(o);
    EXPECT_EQ(q.ready(), id >= 3);
  }
  ASSERT_EQ(q.size(), 3u);
  EXPECT_EQ(id_of(q.frames()[0]), 2);  // oldest first
  EXPECT_EQ(id_of(q.frames()[2]), 4);
  o.rgb = frame(9);
  o.history = {frame(5), frame(6), frame(7)};  // enough history: the last two, then the current
  q.push(o);
  EXPECT_EQ(id_of(q.frames()[0]), 6);
  EXPECT_EQ(id_of(q.frames()[1]), 7);
  EXPECT_EQ(id_of(q.frames()[2]), 9);
  q.clear();
  EXPECT_FALSE(q.ready());
}

TEST(ContextQueue, AStrideHandsOutEveryKthFrame) {
  // context 2, stride 3: frames t-6, t-3, t of the last 7.
  const auto frame = [](int id) { return cv::Mat(1, 1, CV_8UC3, cv::Scalar(id, 0, 0)); };
  const auto id_of = [](const cv::Mat& m) { return static_cast<int>(m.at<cv::Vec3b>(0, 0)[0]); };
  ContextQueue q(2, [](const cv::Mat& rgb) { return rgb.clone(); }, 3);
  EXPECT_EQ(q.capacity(), 7u);
  Observation o;
  for (int id = 1; id <= 9; ++id) {
    o.rgb = frame(id);
    q.push(o);
    EXPECT_EQ(q.ready(), id >= 7);
  }
  const std::vector<cv::Mat> f = q.frames();
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(id_of(f[0]), 3);
  EXPECT_EQ(id_of(f[1]), 6);
  EXPECT_EQ(id_of(f[2]), 9);
}

TEST(ActionDecoding, GnmVintSumsDeltasAndNormalisesTheHeading) {
  // (dx, dy, c, s) rows; the (c, s) of row 1 is (0, 2): heading +pi/2 once normalised.
  const float action[] = {1.0f, 0.0f, 3.0f, 0.0f, 0.5f, 0.5f, 0.0f, 2.0f, 0.0f, -1.0f, -1.0f, 0.0f};
  const std::vector<Pose2> model = decode_gnm_vint(action, 3, HeadingSource::kModel);
  ASSERT_EQ(model.size(), 4u);
  EXPECT_EQ(model[0].x, 0.0);
  EXPECT_DOUBLE_EQ(model[1].x, 1.0);
  EXPECT_DOUBLE_EQ(model[2].x, 1.5);
  EXPECT_DOUBLE_EQ(model[2].y, 0.5);
  EXPECT_DOUBLE_EQ(model[3].y, -0.5);
  EXPECT_DOUBLE_EQ(model[1].theta, 0.0);
  EXPECT_DOUBLE_EQ(model[2].theta, M_PI / 2);
  EXPECT_DOUBLE_EQ(std::abs(model[3].theta), M_PI);
  const std::vector<Pose2> geometry = decode_gnm_vint(action, 3, HeadingSource::kGeometry);
  EXPECT_DOUBLE_EQ(geometry[1].theta, std::atan2(0.5, 0.5));  // direction of segment 1 -> 2
  const Trajectory metric = to_metric(model, 0.5, 2.0);
  EXPECT_DOUBLE_EQ(metric.poses[2].x, 0.75);
  EXPECT_DOUBLE_EQ(metric.poses[2].y, 0.25);
  EXPECT_DOUBLE_EQ(metric.poses[2].theta, M_PI / 2);
  EXPECT_EQ(metric.frame, Frame::kRobot);
  EXPECT_EQ(metric.dt, 2.0);
}

TEST(ActionDecoding, NomadUnnormalisesWithActionStatsThenSums) {
  // n = -1 -> min, n = 1 -> max, n = 0 -> midpoint: dx in [-2.5, 5], dy in [-4, 4].
  const float naction[] = {-1.0f, -1.0f, 1.0f, 1.0f, 0.0f, 0.0f};
  const std::vector<Pose2> p = decode_nomad(naction, 3, ActionStats{});
  ASSERT_EQ(p.size(), 4u);
  EXPECT_DOUBLE_EQ(p[1].x, -2.5);
  EXPECT_DOUBLE_EQ(p[1].y, -4.0);
  EXPECT_DOUBLE_EQ(p[2].x, 2.5);
  EXPECT_DOUBLE_EQ(p[2].y, 0.0);
  EXPECT_DOUBLE_EQ(p[3].x, 3.75);
  EXPECT_DOUBLE_EQ(p[3].y, 0.0);
  EXPECT_DOUBLE_EQ(p[1].theta, std::atan2(4.0, 5.0));  // segment 1 -> 2
  EXPECT_DOUBLE_EQ(p[2].theta, 0.0);                   // segment 2 -> 3 is along +x
}

TEST(DepthInputSize, FollowsUpstreamsLowerBoundMultipleOf14Rule) {
  using depth::network_input_size;
  EXPECT_EQ(network_input_size({96, 96}, 518), cv::Size(518, 518));
  EXPECT_EQ(network_input_size({640, 480}, 518), cv::Size(686, 518));  // upstream's well-known 518x686
  EXPECT_EQ(network_input_size({84, 64}, 56), cv::Size(70, 56));       // 73.5 / 14 = 5.25 -> 70
  EXPECT_EQ(network_input_size({96, 96}, 252), cv::Size(252, 252));
  // 539 / 14 = 38.5: numpy rounds half to even (38 -> 532), not up (39 -> 546).
  EXPECT_EQ(network_input_size({539, 518}, 518), cv::Size(532, 518));
  // Rounding below input_size takes the next multiple up instead: round(20 / 14) * 14 = 14 < 20 -> 28.
  EXPECT_EQ(network_input_size({20, 20}, 20), cv::Size(28, 28));
  EXPECT_THROW(network_input_size({0, 10}, 14), std::invalid_argument);
}

}  // namespace
}  // namespace saferpath::models
