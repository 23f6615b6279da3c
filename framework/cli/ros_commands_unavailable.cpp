// Builds without ROS 1: the bag commands say what to install (docs/ros.md).
#include "commands.h"
#include "replay_sources.h"

namespace saferpath::cli {
namespace {

[[noreturn]] void no_ros(const std::string& what) {
  throw UsageError(what + " needs ROS 1, and this saferpath was built without it: install libroscpp-dev "
                   "librosbag-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev (scripts/install-deps) "
                   "and rebuild");
}

}  // namespace

std::unique_ptr<ReplaySource> bag_source(const Arguments&) { no_ros("replay --bag"); }

int topomap_from_bag(const Arguments&) { no_ros("topomap from-bag"); }

}  // namespace saferpath::cli
