#pragma once
// saferpath_sim_ros: the simulator as a ROS robot (docs/ros.md, "The simulator over ROS"). One
// trial's world of an experiment: it publishes the robot's camera (RGB and metric depth) and
// odometry, applies the velocity it receives, and says how the trial ended, so the whole loop
// (simulator → saferpath_ros → simulator) can run over ROS.

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <geometry_msgs/Twist.h>
#include <ros/ros.h>

#include "saferpath/command.h"
#include "saferpath/experiment/experiment_spec.h"
#include "saferpath/parameter_binding.h"

namespace saferpath::ros1 {

// No defaults here: sim_ros_parameters() fills every field from the schema.
struct SimRosSettings {
  std::string experiment;
  int trial;
  std::string seeds;           // "evaluation" or "tuning"
  double real_time_factor;     // simulated seconds per wall second
  bool publish_clock;          // publish /clock (for nodes with /use_sim_time)
  std::string image_topic, depth_topic, odom_topic, cmd_vel_topic;
  std::string odom_frame, camera_frame;
  double cmd_timeout;          // s of simulated time: an older command is replaced by a stop
  double odom_rate;            // Hz
};

// The sim node's private parameters (~experiment, ~trial, ~seeds, ~real_time_factor, ...).
const BoundParameters<SimRosSettings>& sim_ros_parameters();

// How the simulated trial ended.
struct SimRosOutcome {
  std::string outcome;  // "success", "collision", "stuck" or "timeout" (experiment::outcome_name)
  double time = 0.0;    // simulated seconds
  int collisions = 0;
  double path_length = 0.0;
};

class SimRosRobot {
 public:
  // Loads the experiment (throws ConfigError) and trial `settings.trial`'s world; advertises
  // the camera, depth, odometry and ~outcome (latched std_msgs/String), /clock when asked, and
  // subscribes to the velocity topic.
  SimRosRobot(const SimRosSettings& settings, const std::vector<std::string>& overrides, ros::NodeHandle nh,
              ros::NodeHandle private_nh);
  ~SimRosRobot();

  // Runs the trial until success or its time limit (or until `keep_going` returns false),
  // paced at the real-time factor, and publishes the outcome. Callbacks must be served by
  // another thread (an AsyncSpinner).
  SimRosOutcome run(const std::function<bool()>& keep_going);

 private:
  void on_command(const geometry_msgs::TwistConstPtr& message);

  SimRosSettings settings_;
  experiment::ExperimentSpec spec_;
  ros::NodeHandle nh_, private_nh_;
  ros::Publisher image_pub_, depth_pub_, odom_pub_, clock_pub_, outcome_pub_;
  ros::Subscriber cmd_sub_;
  std::mutex command_mutex_;
  Command command_ = Command::stop();
  double command_time_ = -1.0;  // simulated time it arrived; negative: none yet
  double now_ = 0.0;            // simulated time, for the callback
};

}  // namespace saferpath::ros1
