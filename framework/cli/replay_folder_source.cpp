// folder_source(): the frames of a folder for `saferpath replay --images DIR [--odom CSV]`.
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "replay_inputs.h"
#include "replay_sources.h"

namespace saferpath::cli {
namespace fs = std::filesystem;
namespace {

class FolderSource final : public ReplaySource {
 public:
  FolderSource(FrameList frames, std::vector<RobotState> odometry, std::string folder)
      : frames_(std::move(frames)), odometry_(std::move(odometry)), folder_(std::move(folder)) {}

  std::size_t size() const override { return frames_.frames.size(); }
  std::vector<std::string> skipped() const override { return frames_.skipped; }
  std::string description() const override { return folder_; }
  bool has_odometry() const override { return !odometry_.empty(); }

  bool next(ReplayFrame& frame) override {
    if (next_ >= frames_.frames.size()) return false;
    const std::string& path = frames_.frames[next_];
    frame = ReplayFrame{};
    frame.name = fs::path(path).filename().string();
    if (!odometry_.empty()) {
      frame.has_state = true;
      frame.state = odometry_[next_];
    }
    ++next_;
    cv::Mat bgr;
    try {
      bgr = cv::imread(path, cv::IMREAD_COLOR);
    } catch (const cv::Exception& e) {
      frame.error = "cannot decode the image " + path + " (OpenCV refused it: " + e.err + ")";
      return true;
    }
    if (bgr.empty()) {
      frame.error = "cannot read the image " + path;
      return true;
    }
    cv::cvtColor(bgr, frame.rgb, cv::COLOR_BGR2RGB);
    return true;
  }

 private:
  FrameList frames_;
  std::vector<RobotState> odometry_;
  std::string folder_;
  std::size_t next_ = 0;
};

}  // namespace

std::unique_ptr<ReplaySource> folder_source(const Arguments& args) {
  FrameList listed = list_frames(args.value("--images"));
  std::vector<RobotState> odometry;
  if (args.has("--odom")) {
    odometry = read_odometry_csv(args.value("--odom"));
    if (odometry.size() != listed.frames.size())
      throw UsageError("--odom " + args.value("--odom") + " has " + std::to_string(odometry.size()) + " rows for " +
                       std::to_string(listed.frames.size()) +
                       " images; give one row per image, in the images' order");
  }
  return std::make_unique<FolderSource>(std::move(listed), std::move(odometry), args.value("--images"));
}

}  // namespace saferpath::cli
