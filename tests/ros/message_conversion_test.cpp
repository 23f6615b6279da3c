// ROS message conversions and bag odometry interpolation: known answers.
#include "saferpath/ros/message_conversion.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "saferpath/ros/bag_reading.h"

namespace saferpath::ros1 {
namespace {

sensor_msgs::Image image_of(const std::string& encoding, int width, int height, int channels, std::vector<unsigned char> data) {
  sensor_msgs::Image m;
  m.encoding = encoding;
  m.width = static_cast<std::uint32_t>(width);
  m.height = static_cast<std::uint32_t>(height);
  m.step = static_cast<std::uint32_t>(width * channels);
  m.data = std::move(data);
  return m;
}

TEST(RosConversion, CameraEncodingsBecomeRgb) {
  const cv::Mat bgr = rgb_from_image(image_of("bgr8", 2, 1, 3, {10, 20, 30, 40, 50, 60}));
  ASSERT_EQ(bgr.type(), CV_8UC3);
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(30, 20, 10));  // channels swapped
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 1), cv::Vec3b(60, 50, 40));
  const cv::Mat rgb = rgb_from_image(image_of("rgb8", 1, 1, 3, {1, 2, 3}));
  EXPECT_EQ(rgb.at<cv::Vec3b>(0, 0), cv::Vec3b(1, 2, 3));
  const cv::Mat mono = rgb_from_image(image_of("mono8", 1, 1, 1, {77}));
  EXPECT_EQ(mono.at<cv::Vec3b>(0, 0), cv::Vec3b(77, 77, 77));
  const cv::Mat rgba = rgb_from_image(image_of("bgra8", 1, 1, 4, {5, 6, 7, 255}));
  EXPECT_EQ(rgba.at<cv::Vec3b>(0, 0), cv::Vec3b(7, 6, 5));
  // Rows padded beyond width * channels (step) are read by step.
  sensor_msgs::Image padded = image_of("rgb8", 1, 2, 3, {1, 2, 3, 0, 4, 5, 6, 0});
  padded.step = 4;
  EXPECT_EQ(rgb_from_image(padded).at<cv::Vec3b>(1, 0), cv::Vec3b(4, 5, 6));
}

TEST(RosConversion, BadCameraMessagesAreRefusedWithTheReason) {
  try {
    rgb_from_image(image_of("yuv422", 2, 1, 2, {0, 0, 0, 0}));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'yuv422' is not supported"), std::string::npos) << e.what();
  }
  try {
    rgb_from_image(image_of("rgb8", 4, 4, 3, {1, 2, 3}));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("do not hold 4x4 pixels"), std::string::npos) << e.what();
  }
  sensor_msgs::CompressedImage junk;
  junk.format = "jpeg";
  junk.data = {1, 2, 3, 4};
  EXPECT_THROW(rgb_from_compressed(junk), std::invalid_argument);
}

TEST(RosConversion, CompressedPngDecodesToTheSamePixels) {
  cv::Mat rgb(3, 4, CV_8UC3);
  cv::randu(rgb, 0, 255);
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  sensor_msgs::CompressedImage m;
  m.format = "png";
  cv::imencode(".png", bgr, m.data);
  EXPECT_EQ(cv::norm(rgb_from_compressed(m), rgb, cv::NORM_INF), 0.0);
}

TEST(RosConversion, DepthInMillimetresBecomesMetresAndNoReturnInfinity) {
  sensor_msgs::Image m = image_of("16UC1", 2, 1, 2, {0xE8, 0x03, 0x00, 0x00});  // 1000 mm, 0
  const cv::Mat depth = depth_from_image(m);
  ASSERT_EQ(depth.type(), CV_32FC1);
  EXPECT_FLOAT_EQ(depth.at<float>(0, 0), 1.0f);
  EXPECT_TRUE(std::isinf(depth.at<float>(0, 1)));
  const cv::Mat metres(1, 2, CV_32FC1, cv::Scalar(2.5f));
  EXPECT_EQ(cv::norm(depth_from_image(image_from_depth(metres, "c", 1.0)), metres, cv::NORM_INF), 0.0);
  EXPECT_THROW(depth_from_image(image_of("rgb8", 1, 1, 3, {0, 0, 0})), std::invalid_argument);
}

TEST(RosConversion, OdometryYawUsesTheFullQuaternion) {
  nav_msgs::Odometry o;
  o.pose.pose.position.x = 1.5;
  o.pose.pose.position.y = -2.0;
  // Yaw 0.7 after a roll of 0.2 (q = q_yaw * q_roll): the yaw formula ignores the roll.
  const double cy = std::cos(0.35), sy = std::sin(0.35), cr = std::cos(0.1), sr = std::sin(0.1);
  o.pose.pose.orientation.w = cy * cr;
  o.pose.pose.orientation.x = cy * sr;
  o.pose.pose.orientation.y = sy * sr;
  o.pose.pose.orientation.z = sy * cr;
  o.twist.twist.linear.x = 0.15;
  o.twist.twist.angular.z = -0.3;
  const RobotState s = state_from_odometry(o, 12.0);
  EXPECT_DOUBLE_EQ(s.pose.x, 1.5);
  EXPECT_DOUBLE_EQ(s.pose.y, -2.0);
  EXPECT_NEAR(s.pose.theta, 0.7, 1e-12);
  EXPECT_DOUBLE_EQ(s.v, 0.15);
  EXPECT_DOUBLE_EQ(s.omega, -0.3);
  EXPECT_DOUBLE_EQ(s.time, 12.0);
}

TEST(RosConversion, PathsAreInTheOdomFrameAndTheScoreMapRunsFromFreeToObstacle) {
  const Trajectory robot_frame = Trajectory::from_points({{0, 0}, {1, 0}}, 0.5, Frame::kRobot, Pose2{2.0, 1.0, M_PI / 2});
  const nav_msgs::Path path = path_from_trajectory(robot_frame, "odom", 5.0);
  ASSERT_EQ(path.poses.size(), 2u);
  EXPECT_NEAR(path.poses[1].pose.position.x, 2.0, 1e-12);  // 1 m ahead of a robot facing +y
  EXPECT_NEAR(path.poses[1].pose.position.y, 2.0, 1e-12);
  EXPECT_EQ(path.header.frame_id, "odom");
  EXPECT_DOUBLE_EQ(path.header.stamp.toSec(), 5.0);

  const nav_msgs::OccupancyGrid free = occupancy_from_field(UniformScoreField(-1.0), Pose2{}, 8, 0.1, "odom", 1.0);
  ASSERT_EQ(free.data.size(), 64u);
  for (std::int8_t v : free.data) EXPECT_EQ(v, 0);
  const nav_msgs::OccupancyGrid half = occupancy_from_field(UniformScoreField(0.5), Pose2{1.0, 0.0, 0.0}, 8, 0.1, "odom", 1.0);
  EXPECT_EQ(half.data[10], 75);
  EXPECT_NEAR(half.info.origin.position.x, 1.0, 1e-12);  // the grid starts at the robot
  EXPECT_NEAR(half.info.origin.position.y, -0.4, 1e-12);  // and is centred on its heading
}

TEST(BagOdometry, StatesAreInterpolatedBetweenMessagesAlongTheShorterArc) {
  std::vector<RobotState> odometry(2);
  odometry[0].time = 1.0;
  odometry[0].pose = {0.0, 0.0, 3.0};
  odometry[0].v = 0.1;
  odometry[1].time = 2.0;
  odometry[1].pose = {1.0, 2.0, -3.0};
  odometry[1].v = 0.3;
  RobotState s;
  ASSERT_TRUE(odometry_at(odometry, 1.5, 0.5, s));
  EXPECT_DOUBLE_EQ(s.pose.x, 0.5);
  EXPECT_DOUBLE_EQ(s.pose.y, 1.0);
  EXPECT_NEAR(std::abs(s.pose.theta), M_PI, 1e-12);  // through pi, not through 0
  EXPECT_DOUBLE_EQ(s.v, 0.2);
  EXPECT_DOUBLE_EQ(s.time, 1.5);
  ASSERT_TRUE(odometry_at(odometry, 2.0, 0.5, s));
  EXPECT_DOUBLE_EQ(s.pose.y, 2.0);
  EXPECT_TRUE(odometry_at(odometry, 2.4, 0.5, s));   // the last message stands for 0.5 s
  EXPECT_FALSE(odometry_at(odometry, 2.6, 0.5, s));
  EXPECT_FALSE(odometry_at(odometry, 0.9, 0.5, s));  // before the first message: unknown
}

TEST(OdometryHistory, KeepsItsSpanAndStartsOverWhenTheClockGoesBack) {
  OdometryHistory history(1.0);
  for (int k = 0; k <= 20; ++k) {
    RobotState s;
    s.time = 0.1 * k;
    s.pose = {0.1 * k, 0.0, 0.0};
    history.add(s);
  }
  RobotState s;
  ASSERT_TRUE(history.at(1.55, 0.1, s));
  EXPECT_NEAR(s.pose.x, 1.55, 1e-12);
  EXPECT_FALSE(history.at(0.5, 0.1, s));  // older than the 1 s kept (the history starts at 1.0 s)
  EXPECT_TRUE(history.at(1.0, 0.1, s));
  EXPECT_TRUE(history.at(2.08, 0.1, s));  // just past the newest: the newest
  EXPECT_NEAR(s.pose.x, 2.0, 1e-12);
  EXPECT_FALSE(history.at(2.2, 0.1, s));
  RobotState restart;
  restart.time = 0.05;  // a restarted simulation
  history.add(restart);
  EXPECT_FALSE(history.at(1.55, 0.1, s));
  EXPECT_TRUE(history.at(0.05, 0.1, s));
}

}  // namespace
}  // namespace saferpath::ros1
