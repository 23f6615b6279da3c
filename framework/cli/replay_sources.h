#pragma once
// Where `saferpath replay` reads its frames: a folder of images (with an optional odometry CSV)
// or, in builds with ROS 1, a bag. Both give the replay loop the same frames.

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "arguments.h"
#include "saferpath/command.h"

namespace saferpath::cli {

// One recorded frame.
struct ReplayFrame {
  std::string name;   // frames.csv's image column: the file name, or "TOPIC#INDEX" for a bag
  cv::Mat rgb;        // CV_8UC3 RGB as recorded (any size); empty when `error` is set
  std::string error;  // why the frame cannot be planned (the robot stops for it)
  std::string error_title = "unreadable frame";  // the overlay's caption for such a frame
  bool has_state = false;  // the recording has odometry at this frame
  RobotState state;        // with has_state: pose, velocity and capture time (seconds)
};

class ReplaySource {
 public:
  virtual ~ReplaySource() = default;
  virtual std::size_t size() const = 0;
  // Reads the next frame; false after the last.
  virtual bool next(ReplayFrame& frame) = 0;
  // Entries that look like frames but were left out ("PATH: why").
  virtual std::vector<std::string> skipped() const { return {}; }
  // For the first line of the output: "FOLDER", "BAG topic T".
  virtual std::string description() const = 0;
  // Whether the frames carry odometry (else the pipeline's own commands are dead-reckoned).
  virtual bool has_odometry() const = 0;
};

// --images DIR [--odom CSV]: the folder's images in natural order. Throws UsageError for a
// missing folder or an --odom with another number of rows.
std::unique_ptr<ReplaySource> folder_source(const Arguments& args);

// --bag FILE --image-topic T [--odom-topic O]: the bag's camera messages in bag order, each
// with the odometry interpolated at its stamp (docs/ros.md, "Recorded data"). Throws
// UsageError in builds without ROS 1, naming the packages to install.
std::unique_ptr<ReplaySource> bag_source(const Arguments& args);

}  // namespace saferpath::cli
