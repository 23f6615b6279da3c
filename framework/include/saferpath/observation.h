#pragma once
// One camera frame as the pipeline sees it.

#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "saferpath/command.h"

namespace saferpath {

// A camera frame with its context. Images are shallow cv::Mat handles: a stage must not
// modify pixel data it did not allocate (clone first).
struct Observation {
  std::uint64_t sequence = 0;  // frame counter, strictly increasing within a run
  double time = 0.0;           // capture time, seconds (same clock as RobotState::time)
  cv::Mat rgb;                 // CV_8UC3, **RGB** channel order, camera resolution
  std::vector<cv::Mat> history;  // earlier RGB frames, oldest first, newest last (may be empty)
  cv::Mat depth;               // optional metric depth along the optical axis, CV_32FC1, metres;
                               // empty when the robot has no depth sensor
  cv::Mat relative_depth;      // optional relative inverse depth the caller already has (a stereo
                               // disparity, another network's output): one channel, float or
                               // double, larger = nearer, any scale; read by `given_depth`
  RobotState state;            // robot state at capture (odom pose = capture pose)
};

}  // namespace saferpath
