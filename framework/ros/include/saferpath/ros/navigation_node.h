#pragma once
// saferpath_ros: the pipeline as a ROS 1 node (docs/ros.md). Camera frames are planned on a
// thread of their own; velocity commands go out at the control rate from another, so a slow
// frame never delays a command. Stale input, a failed stage, or stopping the node gives a
// zero twist, never a stale or non-finite one.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>

#include "saferpath/logger.h"
#include "saferpath/mission.h"
#include "saferpath/parameters.h"
#include "saferpath/pipeline.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/robot_description.h"
#include "saferpath/ros/odometry_history.h"
#include "saferpath/ros_node_settings.h"

namespace saferpath::ros1 {

// What the node runs: a validated `pipeline:` section (from a pipeline file, or an experiment's
// method), its robot, seed and mission, and the node's own settings.
struct NodeSetup {
  std::string source;  // what it was loaded from, for the log ("configs/ros/visualnav.yaml")
  Parameters pipeline;
  RobotDescription robot;
  std::uint64_t seed = 0;
  std::shared_ptr<const MissionContext> mission;  // null on a robot; the trial's in simulation
  RosNodeSettings settings;
  LogLevel log_level = LogLevel::kWarn;
};

// Reads the node's private parameters (~config or ~experiment/~method/~trial/~seeds, ~set,
// ~topomap and the `ros:` keys; docs/ros.md, "Parameters") and loads what they name into
// `registry`. Throws ConfigError (file, line, key, value, rule; "ROS parameter /node/key" for
// parameters) or std::runtime_error.
NodeSetup load_node_setup(const ros::NodeHandle& private_nh, PluginRegistry& registry);

class NavigationNode {
 public:
  // Builds the pipeline (throws PluginError/ConfigError), subscribes and advertises on `nh`
  // (topics of the settings) and `private_nh` (~guidance, ~trajectory, ~overlay, ~decision,
  // ~timings, ~latency), and starts the planning and control threads. Callbacks run on the
  // caller's spinner.
  NavigationNode(const NodeSetup& setup, const PluginRegistry& registry, Logger logger, ros::NodeHandle nh,
                 ros::NodeHandle private_nh);
  // stop().
  ~NavigationNode();
  NavigationNode(const NavigationNode&) = delete;
  NavigationNode& operator=(const NavigationNode&) = delete;

  // Stops both threads and publishes a zero twist (three times over 0.2 s of wall time, so a
  // subscriber receives it before the node goes), then logs what the node received and did.
  // Idempotent.
  void stop();

 private:
  // What the node received and did, logged when it stops.
  struct Counters {
    std::uint64_t frames_received = 0;   // camera messages that decoded
    std::uint64_t frames_planned = 0;    // frames the pipeline ran on
    std::uint64_t frames_dropped = 0;    // replaced by a newer one while the planner was busy
    std::uint64_t bad_frames = 0;        // camera messages that did not decode
    std::uint64_t commands = 0;          // twists published
    std::uint64_t stale_stops = 0;       // zero twists for stale or missing input
  };

  struct Frame {
    cv::Mat rgb;
    double stamp = 0.0;    // header stamp (receive time when zero)
    double arrival = 0.0;  // ROS time when it arrived
    std::chrono::steady_clock::time_point arrival_wall;
  };

  void on_image(const sensor_msgs::ImageConstPtr& message);
  void on_compressed(const sensor_msgs::CompressedImageConstPtr& message);
  void on_odometry(const nav_msgs::OdometryConstPtr& message);
  void on_depth(const sensor_msgs::ImageConstPtr& message);
  // Decodes a camera message (a bad one is counted and logged, never planned) and queues it.
  void accept_decoded(const std::function<cv::Mat()>& decode, const ros::Time& stamp);
  void accept_frame(cv::Mat rgb, const ros::Time& stamp);
  void planning_loop();
  void control_loop();
  void control_tick(double now);
  // Publishes on ~latency the time from the arrival of `frame`'s image to now (its first command).
  void report_latency(std::uint64_t frame);
  void publish_frame(const Observation& observation, const FrameReport& report);
  std::string odom_frame_id() const;

  const RosNodeSettings settings_;
  Logger logger_;
  Pipeline pipeline_;
  ros::NodeHandle nh_, private_nh_;
  ros::Subscriber image_sub_, odom_sub_, depth_sub_;
  ros::Publisher cmd_pub_, guidance_pub_, trajectory_pub_, overlay_pub_, decision_pub_, timings_pub_, latency_pub_,
      goal_pub_, score_map_pub_;

  mutable std::mutex input_mutex_;  // guards everything down to `counters_`
  std::condition_variable input_changed_;
  std::optional<Frame> pending_;
  bool have_image_ = false, have_odom_ = false, have_depth_ = false;
  double last_image_ = 0.0, last_odom_ = 0.0;  // ROS time of arrival
  RobotState odometry_;  // the latest, timed by its arrival
  OdometryHistory odometry_history_;  // timed by the messages' stamps
  std::string odometry_frame_;
  cv::Mat depth_;
  double depth_stamp_ = 0.0;
  bool warned_size_ = false, warned_depth_ = false, warned_stamps_ = false;
  // The latest planned frame: which sequence, and when its image arrived (for ~latency).
  std::uint64_t planned_sequence_ = 0;
  bool planned_any_ = false;
  std::chrono::steady_clock::time_point planned_arrival_wall_;
  Counters counters_;

  std::atomic<bool> stopping_{false};
  bool stopped_ = false;
  std::mutex stop_mutex_;
  std::condition_variable stop_requested_;
  std::uint64_t latency_reported_ = 0;
  bool latency_any_ = false;
  std::string stale_kind_;  // the control thread's: which input was stale at the last tick
  std::thread planning_thread_, control_thread_;
};

}  // namespace saferpath::ros1
