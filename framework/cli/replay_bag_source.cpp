// bag_source(): the frames of a ROS 1 bag for `saferpath replay --bag FILE` (builds with ROS).
#include "replay_sources.h"
#include "saferpath/ros/bag_reading.h"

namespace saferpath::cli {
namespace {

// Odometry may end a little before the last frame: its last message stands for up to this long.
constexpr double kOdometryExtrapolation = 0.5;  // s

class BagSource final : public ReplaySource {
 public:
  BagSource(const std::string& bag, const std::string& image_topic, const std::string& odom_topic)
      : reader_(bag, image_topic), bag_(bag), image_topic_(image_topic), odom_topic_(odom_topic) {
    if (!odom_topic.empty()) odometry_ = ros1::read_bag_odometry(bag, odom_topic);
  }

  std::size_t size() const override { return reader_.size(); }
  std::string description() const override { return bag_ + " topic " + image_topic_; }
  bool has_odometry() const override { return !odom_topic_.empty(); }

  bool next(ReplayFrame& frame) override {
    ros1::BagImage image;
    if (!reader_.next(image)) return false;
    frame = ReplayFrame{};
    frame.name = image_topic_ + "#" + std::to_string(image.index);
    frame.rgb = std::move(image.rgb);
    frame.error = image.error;
    if (!odom_topic_.empty()) {
      frame.has_state = ros1::odometry_at(odometry_, image.time, kOdometryExtrapolation, frame.state);
      if (!frame.has_state && frame.error.empty()) {
        frame.error = "no odometry on " + odom_topic_ + " around the frame's stamp " + std::to_string(image.time) +
                      " s (odometry from " + std::to_string(odometry_.front().time) + " to " +
                      std::to_string(odometry_.back().time) + " s)";
        frame.error_title = "no odometry";
        frame.rgb.release();
      }
    }
    return true;
  }

 private:
  ros1::BagImageReader reader_;
  std::string bag_, image_topic_, odom_topic_;
  std::vector<RobotState> odometry_;
};

}  // namespace

std::unique_ptr<ReplaySource> bag_source(const Arguments& args) {
  if (!args.has("--image-topic")) throw UsageError("replay --bag needs --image-topic TOPIC (the camera)");
  return std::make_unique<BagSource>(args.value("--bag"), args.value("--image-topic"), args.value("--odom-topic"));
}

}  // namespace saferpath::cli
