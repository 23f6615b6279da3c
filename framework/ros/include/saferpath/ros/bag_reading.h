#pragma once
// Reading camera frames and odometry from a ROS 1 bag (rosbag C++ API): what `saferpath replay
// --bag` and `saferpath topomap from-bag` read (docs/ros.md, "Recorded data").

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "saferpath/command.h"
#include "saferpath/ros/odometry_history.h"

namespace saferpath::ros1 {

// One camera message of a bag, in bag order.
struct BagImage {
  std::size_t index = 0;  // 0, 1, ... over the topic's messages
  double time = 0.0;      // header.stamp, or the bag's receive time when the stamp is zero
  cv::Mat rgb;            // CV_8UC3 RGB; empty when `error` is set
  std::string error;      // why the message did not decode (unsupported encoding, corrupt data)
};

// Streams the camera messages of `topic` (sensor_msgs/Image or sensor_msgs/CompressedImage,
// read from the connection's type) one at a time, in bag order, so a bag of any length fits in
// memory. Throws std::runtime_error when the bag cannot be opened or has no messages on the
// topic (the message lists the bag's topics).
class BagImageReader {
 public:
  BagImageReader(const std::string& bag, const std::string& topic);
  ~BagImageReader();
  BagImageReader(const BagImageReader&) = delete;
  BagImageReader& operator=(const BagImageReader&) = delete;

  std::size_t size() const;  // messages on the topic
  // Reads the next message into `image`; false after the last.
  bool next(BagImage& image);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The odometry of `topic` (nav_msgs/Odometry), one state per message, sorted by time (header
// stamp, or receive time when zero). Throws std::runtime_error like BagImageReader.
std::vector<RobotState> read_bag_odometry(const std::string& bag, const std::string& topic);

}  // namespace saferpath::ros1
