#include "saferpath/ros/bag_reading.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>

#include "saferpath/ros/message_conversion.h"

namespace saferpath::ros1 {
namespace {

void open_bag(rosbag::Bag& bag, const std::string& path) {
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error("cannot open the bag " + path + ": " + e.what());
  }
}

std::string topics_of(rosbag::Bag& bag) {
  rosbag::View all(bag);
  std::set<std::string> lines;
  for (const rosbag::ConnectionInfo* c : all.getConnections()) lines.insert("  " + c->topic + " (" + c->datatype + ")");
  std::string out;
  for (const std::string& l : lines) out += "\n" + l;
  return out.empty() ? " (none: the bag is empty)" : out;
}

// A message's time: its header stamp, else when the bag received it.
double message_time(const ros::Time& stamp, const rosbag::MessageInstance& m) {
  return stamp.isZero() ? m.getTime().toSec() : stamp.toSec();
}

[[noreturn]] void no_messages(rosbag::Bag& bag, const std::string& path, const std::string& topic,
                              const std::string& wanted) {
  throw std::runtime_error("the bag " + path + " has no " + wanted + " messages on " + topic + "; its topics:" +
                           topics_of(bag));
}

}  // namespace

struct BagImageReader::State {
  rosbag::Bag bag;
  std::unique_ptr<rosbag::View> view;
  rosbag::View::iterator at;
  std::size_t count = 0, next = 0;
};

BagImageReader::BagImageReader(const std::string& path, const std::string& topic) : state_(std::make_unique<State>()) {
  open_bag(state_->bag, path);
  state_->view = std::make_unique<rosbag::View>(state_->bag, rosbag::TopicQuery(std::vector<std::string>{topic}));
  for (const rosbag::ConnectionInfo* c : state_->view->getConnections())
    if (c->datatype != "sensor_msgs/Image" && c->datatype != "sensor_msgs/CompressedImage")
      throw std::runtime_error("the bag " + path + " carries " + c->datatype + " on " + topic +
                               ", not sensor_msgs/Image or sensor_msgs/CompressedImage");
  state_->count = state_->view->size();
  if (state_->count == 0) no_messages(state_->bag, path, topic, "camera");
  state_->at = state_->view->begin();
}

BagImageReader::~BagImageReader() = default;

std::size_t BagImageReader::size() const { return state_->count; }

bool BagImageReader::next(BagImage& image) {
  if (state_->at == state_->view->end()) return false;
  const rosbag::MessageInstance& m = *state_->at;
  image = BagImage{};
  image.index = state_->next++;
  image.time = m.getTime().toSec();
  try {
    if (const auto raw = m.instantiate<sensor_msgs::Image>()) {
      image.time = message_time(raw->header.stamp, m);
      image.rgb = rgb_from_image(*raw);
    } else if (const auto packed = m.instantiate<sensor_msgs::CompressedImage>()) {
      image.time = message_time(packed->header.stamp, m);
      image.rgb = rgb_from_compressed(*packed);
    } else {
      image.error = "message " + std::to_string(image.index) + " is a " + m.getDataType() + ", not an image";
    }
  } catch (const std::exception& e) {
    image.rgb.release();
    image.error = "message " + std::to_string(image.index) + " on " + m.getTopic() + ": " + e.what();
  }
  ++state_->at;
  return true;
}

std::vector<RobotState> read_bag_odometry(const std::string& path, const std::string& topic) {
  rosbag::Bag bag;
  open_bag(bag, path);
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{topic}));
  std::vector<RobotState> out;
  for (const rosbag::MessageInstance& m : view) {
    const auto odometry = m.instantiate<nav_msgs::Odometry>();
    if (!odometry)
      throw std::runtime_error("the bag " + path + " carries " + m.getDataType() + " on " + topic +
                               ", not nav_msgs/Odometry");
    const RobotState s = state_from_odometry(*odometry, message_time(odometry->header.stamp, m));
    if (!s.is_finite())
      throw std::runtime_error("the bag " + path + ": odometry message " + std::to_string(out.size()) + " on " +
                               topic + " is not finite");
    out.push_back(s);
  }
  if (out.empty()) no_messages(bag, path, topic, "nav_msgs/Odometry");
  std::stable_sort(out.begin(), out.end(), [](const RobotState& a, const RobotState& b) { return a.time < b.time; });
  return out;
}

}  // namespace saferpath::ros1
