#include "saferpath/ros/message_conversion.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace saferpath::ros1 {
namespace {

ros::Time stamp_of(double seconds) { return seconds > 0.0 ? ros::Time(seconds) : ros::Time(); }

// The message's pixels as a cv::Mat header of `type` (no copy); checks the declared sizes.
cv::Mat view_of(const sensor_msgs::Image& image, int type) {
  const std::size_t row = static_cast<std::size_t>(image.width) * CV_ELEM_SIZE(type);
  if (image.width == 0 || image.height == 0)
    throw std::invalid_argument("the image is empty (" + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + ")");
  if (image.step < row || image.data.size() < static_cast<std::size_t>(image.step) * image.height)
    throw std::invalid_argument("the image's data (" + std::to_string(image.data.size()) + " bytes, step " +
                                std::to_string(image.step) + ") do not hold " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " pixels of " + image.encoding);
  if (image.is_bigendian && CV_ELEM_SIZE1(type) > 1)
    throw std::invalid_argument("big-endian " + image.encoding + " images are not supported");
  return cv::Mat(static_cast<int>(image.height), static_cast<int>(image.width), type,
                 const_cast<unsigned char*>(image.data.data()), image.step);
}

// `image`'s pixels, row by row without padding, as a message of `encoding`.
sensor_msgs::Image image_message(const cv::Mat& image, const std::string& encoding, const std::string& frame_id,
                                 double stamp) {
  sensor_msgs::Image m;
  m.header.frame_id = frame_id;
  m.header.stamp = stamp_of(stamp);
  m.height = static_cast<std::uint32_t>(image.rows);
  m.width = static_cast<std::uint32_t>(image.cols);
  m.encoding = encoding;
  m.is_bigendian = 0;
  m.step = static_cast<std::uint32_t>(image.cols * image.elemSize());
  m.data.resize(static_cast<std::size_t>(m.step) * m.height);
  for (int r = 0; r < image.rows; ++r)
    std::memcpy(m.data.data() + static_cast<std::size_t>(r) * m.step, image.ptr(r), m.step);
  return m;
}

}  // namespace

cv::Mat rgb_from_image(const sensor_msgs::Image& image) {
  const std::string& e = image.encoding;
  cv::Mat rgb;
  if (e == "rgb8" || e == "8UC3") {
    rgb = view_of(image, CV_8UC3).clone();
  } else if (e == "bgr8") {
    cv::cvtColor(view_of(image, CV_8UC3), rgb, cv::COLOR_BGR2RGB);
  } else if (e == "rgba8") {
    cv::cvtColor(view_of(image, CV_8UC4), rgb, cv::COLOR_RGBA2RGB);
  } else if (e == "bgra8") {
    cv::cvtColor(view_of(image, CV_8UC4), rgb, cv::COLOR_BGRA2RGB);
  } else if (e == "mono8" || e == "8UC1") {
    cv::cvtColor(view_of(image, CV_8UC1), rgb, cv::COLOR_GRAY2RGB);
  } else {
    throw std::invalid_argument("camera image encoding '" + e +
                                "' is not supported (rgb8, bgr8, rgba8, bgra8, mono8, 8UC3)");
  }
  return rgb;
}

cv::Mat rgb_from_compressed(const sensor_msgs::CompressedImage& image) {
  if (image.data.empty()) throw std::invalid_argument("the compressed image has no data");
  cv::Mat bgr;
  try {
    bgr = cv::imdecode(cv::Mat(1, static_cast<int>(image.data.size()), CV_8UC1,
                               const_cast<unsigned char*>(image.data.data())),
                       cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw std::invalid_argument("the compressed image (" + image.format + ") does not decode: " + e.err);
  }
  if (bgr.empty()) throw std::invalid_argument("the compressed image (" + image.format + ") does not decode");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

cv::Mat depth_from_image(const sensor_msgs::Image& image) {
  cv::Mat depth;
  if (image.encoding == "32FC1") {
    depth = view_of(image, CV_32FC1).clone();
    cv::patchNaNs(depth, std::numeric_limits<float>::infinity());
  } else if (image.encoding == "16UC1" || image.encoding == "mono16") {
    view_of(image, CV_16UC1).convertTo(depth, CV_32FC1, 1e-3);
    depth.setTo(std::numeric_limits<float>::infinity(), depth == 0.0f);
  } else {
    throw std::invalid_argument("depth image encoding '" + image.encoding +
                                "' is not supported (32FC1 metres, 16UC1 millimetres)");
  }
  return depth;
}

RobotState state_from_odometry(const nav_msgs::Odometry& odometry, double time) {
  const auto& q = odometry.pose.pose.orientation;
  RobotState s;
  s.pose.x = odometry.pose.pose.position.x;
  s.pose.y = odometry.pose.pose.position.y;
  s.pose.theta = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  s.v = odometry.twist.twist.linear.x;
  s.omega = odometry.twist.twist.angular.z;
  s.time = time;
  return s;
}

geometry_msgs::Twist twist_from_command(const Command& command) {
  geometry_msgs::Twist t;
  t.linear.x = command.v;
  t.angular.z = command.omega;
  return t;
}

nav_msgs::Path path_from_trajectory(const Trajectory& trajectory, const std::string& frame_id, double stamp) {
  const Trajectory odom = trajectory.frame == Frame::kOdom ? trajectory : trajectory.to_odom();
  nav_msgs::Path path;
  path.header.frame_id = frame_id;
  path.header.stamp = stamp_of(stamp);
  for (const Pose2& p : odom.poses) {
    geometry_msgs::PoseStamped s;
    s.header = path.header;
    s.pose.position.x = p.x;
    s.pose.position.y = p.y;
    s.pose.orientation.z = std::sin(0.5 * p.theta);
    s.pose.orientation.w = std::cos(0.5 * p.theta);
    path.poses.push_back(s);
  }
  return path;
}

sensor_msgs::Image image_from_mat(const cv::Mat& image, const std::string& encoding, const std::string& frame_id,
                                  double stamp) {
  if (image.type() != CV_8UC3) throw std::invalid_argument("image_from_mat: the image must be CV_8UC3");
  return image_message(image, encoding, frame_id, stamp);
}

sensor_msgs::Image image_from_depth(const cv::Mat& depth, const std::string& frame_id, double stamp) {
  if (depth.type() != CV_32FC1) throw std::invalid_argument("image_from_depth: the depth must be CV_32FC1");
  return image_message(depth, "32FC1", frame_id, stamp);
}

nav_msgs::OccupancyGrid occupancy_from_field(const ScoreField& field, const Pose2& capture, int cells,
                                             double resolution, const std::string& frame_id, double stamp) {
  nav_msgs::OccupancyGrid grid;
  grid.header.frame_id = frame_id;
  grid.header.stamp = stamp_of(stamp);
  grid.info.map_load_time = grid.header.stamp;
  grid.info.resolution = static_cast<float>(resolution);
  grid.info.width = grid.info.height = static_cast<std::uint32_t>(cells);
  // Cell (row i, column j) covers robot-frame x in [j, j+1) * res, y from -half: the grid's
  // origin is its corner (0, -half) in the robot frame, rotated with the robot.
  const double half = 0.5 * cells * resolution;
  const Point2 corner = capture.transform({0.0, -half});
  grid.info.origin.position.x = corner.x;
  grid.info.origin.position.y = corner.y;
  grid.info.origin.orientation.z = std::sin(0.5 * capture.theta);
  grid.info.origin.orientation.w = std::cos(0.5 * capture.theta);
  const std::size_t n = static_cast<std::size_t>(cells) * static_cast<std::size_t>(cells);
  std::vector<Point2> points(n);
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      points[static_cast<std::size_t>(i) * cells + j] = {(j + 0.5) * resolution, -half + (i + 0.5) * resolution};
  std::vector<double> scores(n);
  std::vector<unsigned char> seen(n);
  field.score(points.data(), n, scores.data());
  field.observed(points.data(), n, seen.data());
  grid.data.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double s = std::isfinite(scores[k]) ? std::clamp(scores[k], -1.0, 1.0) : 1.0;
    grid.data[k] = seen[k] ? static_cast<std::int8_t>(std::lround(50.0 * (s + 1.0))) : static_cast<std::int8_t>(-1);
  }
  return grid;
}

}  // namespace saferpath::ros1
