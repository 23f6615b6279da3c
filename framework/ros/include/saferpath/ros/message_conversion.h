#pragma once
// Conversions between ROS 1 messages and SaferPath's types (docs/ros.md, "Topics").

#include <string>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <opencv2/core/mat.hpp>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>

#include "saferpath/command.h"
#include "saferpath/score_field.h"
#include "saferpath/trajectory.h"

namespace saferpath::ros1 {

// A camera image as the pipeline wants it: CV_8UC3 in RGB order (a deep copy). Accepts the
// encodings rgb8, bgr8, rgba8, bgra8, mono8 and 8UC3 (taken as RGB, as visualnav-transformer
// does). Throws std::invalid_argument naming the encoding or the size mismatch.
cv::Mat rgb_from_image(const sensor_msgs::Image& image);

// A compressed camera image (JPEG or PNG) decoded to RGB. Throws std::invalid_argument when
// the data do not decode.
cv::Mat rgb_from_compressed(const sensor_msgs::CompressedImage& image);

// A depth image in metres, CV_32FC1: 32FC1 is metres, 16UC1 millimetres (0 = no return, which
// becomes +inf, as the simulator's sky). Throws std::invalid_argument for other encodings.
cv::Mat depth_from_image(const sensor_msgs::Image& image);

// The robot state of an odometry message: the planar pose (yaw by the full quaternion
// formula, atan2(2(wz + xy), 1 - 2(y^2 + z^2))), the forward velocity twist.linear.x and the
// yaw rate twist.angular.z; `time` is set to `time`.
RobotState state_from_odometry(const nav_msgs::Odometry& odometry, double time);

// A planar velocity command: linear.x = v, angular.z = omega, the rest zero.
geometry_msgs::Twist twist_from_command(const Command& command);

// A trajectory in the odom frame (robot-frame ones are converted through their capture pose)
// as a nav_msgs/Path stamped `stamp` in `frame_id`.
nav_msgs::Path path_from_trajectory(const Trajectory& trajectory, const std::string& frame_id, double stamp);

// An RGB or BGR image (CV_8UC3) as a sensor_msgs/Image with `encoding` ("rgb8" or "bgr8").
sensor_msgs::Image image_from_mat(const cv::Mat& image, const std::string& encoding, const std::string& frame_id,
                                  double stamp);

// A metric depth image (CV_32FC1, metres; +inf where nothing is seen) as a 32FC1 message.
sensor_msgs::Image image_from_depth(const cv::Mat& depth, const std::string& frame_id, double stamp);

// The score field sampled on a `cells` x `cells` grid of `resolution` metres in the robot frame
// at `capture` (x from 0 ahead of the robot, y centred), placed in the odom frame: occupancy
// 0 (score -1, free) to 100 (score +1), the boundary score 0 at 50; -1 where the field has not
// observed the cell.
nav_msgs::OccupancyGrid occupancy_from_field(const ScoreField& field, const Pose2& capture, int cells,
                                             double resolution, const std::string& frame_id, double stamp);

}  // namespace saferpath::ros1
