// saferpath_ros: runs a SaferPath pipeline as a ROS 1 node (docs/ros.md).
//   saferpath_ros _config:=configs/ros/visualnav_gnm.yaml [_topomap:=DIR] [_set:="[k=v, ...]"] [_KEY:=VALUE ...]
//   saferpath_ros _experiment:=EXP.yaml _method:=NAME [_trial:=I]   (the simulator over ROS)
// Exit status: 0 after a clean shutdown, 2 for a configuration error, 1 for any other failure.
#include <csignal>
#include <iostream>

#include <ros/ros.h>

#include "saferpath/config_error.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/ros/navigation_node.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void request_stop(int) { g_stop = 1; }

// Library messages go to rosconsole (and so to /rosout), each with its component.
saferpath::LogSink rosconsole_sink() {
  return [](saferpath::LogLevel level, const std::string& component, const std::string& message) {
    switch (level) {
      case saferpath::LogLevel::kDebug: ROS_DEBUG_STREAM(component << ": " << message); break;
      case saferpath::LogLevel::kInfo: ROS_INFO_STREAM(component << ": " << message); break;
      case saferpath::LogLevel::kWarn: ROS_WARN_STREAM(component << ": " << message); break;
      default: ROS_ERROR_STREAM(component << ": " << message); break;
    }
  };
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "saferpath", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  ros::NodeHandle nh, private_nh("~");
  saferpath::PluginRegistry registry(saferpath::Logger(rosconsole_sink(), saferpath::LogLevel::kWarn));
  std::unique_ptr<saferpath::ros1::NavigationNode> node;
  try {
    const saferpath::ros1::NodeSetup setup = saferpath::ros1::load_node_setup(private_nh, registry);
    node = std::make_unique<saferpath::ros1::NavigationNode>(
        setup, registry, saferpath::Logger(rosconsole_sink(), setup.log_level), nh, private_nh);
  } catch (const saferpath::ConfigError& e) {
    std::cerr << "saferpath_ros: configuration error:\n" << e.what() << "\n";
    ROS_FATAL_STREAM("saferpath_ros: configuration error: " << e.what());
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "saferpath_ros: " << e.what() << "\n";
    ROS_FATAL_STREAM("saferpath_ros: " << e.what());
    return 1;
  }
  ros::AsyncSpinner spinner(1);
  spinner.start();
  while (!g_stop && ros::ok()) ros::WallDuration(0.02).sleep();
  node->stop();  // zero twist before the node leaves the graph
  spinner.stop();
  node.reset();
  ros::shutdown();
  return 0;
}
