#include "saferpath/ros/sim_ros_robot.h"

#include <chrono>
#include <cmath>
#include <thread>

#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>

#include "saferpath/experiment/trial.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/ros/message_conversion.h"
#include "saferpath/sim/camera_renderer.h"
#include "saferpath/sim/sim_robot.h"

namespace saferpath::ros1 {
namespace {

// /clock starts here rather than at 0, which ROS reads as "no time yet".
constexpr double kClockStart = 1.0;

}  // namespace

const BoundParameters<SimRosSettings>& sim_ros_parameters() {
  static const BoundParameters<SimRosSettings> bound = [] {
    using S = SimRosSettings;
    BoundParameters<S> b;
    b.bind("experiment", &S::experiment, "", "Experiment file whose scene, robot and mission are simulated").required();
    b.bind("trial", &S::trial, 0, "Trial whose world is simulated (its seeded unseen obstacles)").range(0, 1000000);
    b.bind_enum("seeds", &S::seeds, "evaluation", {{"evaluation", "evaluation"}, {"tuning", "tuning"}},
                "The experiment's seed base");
    b.bind("real_time_factor", &S::real_time_factor, 1.0, "Simulated seconds per wall-clock second")
        .greater_than(0)
        .at_most(100);
    b.bind("publish_clock", &S::publish_clock, false,
           "Publish /clock from the simulation (set /use_sim_time for the other nodes; stamps then follow it)");
    b.bind("image_topic", &S::image_topic, "/usb_cam/image_raw", "Camera topic (sensor_msgs/Image, rgb8)");
    b.bind("depth_topic", &S::depth_topic, "/camera/depth/image_raw",
           "Metric depth topic (sensor_msgs/Image, 32FC1 metres); empty: not published");
    b.bind("odom_topic", &S::odom_topic, "/odom", "Odometry topic (nav_msgs/Odometry)");
    b.bind("cmd_vel_topic", &S::cmd_vel_topic, "/cmd_vel_mux/input/navi", "Velocity command topic (geometry_msgs/Twist)");
    b.bind("odom_frame", &S::odom_frame, "odom", "frame_id of the odometry");
    b.bind("camera_frame", &S::camera_frame, "camera", "frame_id of the images");
    b.bind("cmd_timeout", &S::cmd_timeout, 0.5, "A command older than this (simulated time) is replaced by a stop")
        .unit("s")
        .greater_than(0);
    b.bind("odom_rate", &S::odom_rate, 20.0, "Odometry messages per simulated second").unit("Hz").greater_than(0);
    return b;
  }();
  return bound;
}

SimRosRobot::SimRosRobot(const SimRosSettings& settings, const std::vector<std::string>& overrides,
                         ros::NodeHandle nh, ros::NodeHandle private_nh)
    : settings_(settings), nh_(nh), private_nh_(private_nh) {
  PluginRegistry registry(Logger(LogLevel::kWarn));
  spec_ = experiment::load_experiment(settings_.experiment, overrides, registry,
                                      settings_.seeds == "tuning" ? experiment::SeedSet::kTuning
                                                                  : experiment::SeedSet::kEvaluation)
              .spec;
  image_pub_ = nh_.advertise<sensor_msgs::Image>(settings_.image_topic, 1);
  if (!settings_.depth_topic.empty()) depth_pub_ = nh_.advertise<sensor_msgs::Image>(settings_.depth_topic, 1);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>(settings_.odom_topic, 10);
  if (settings_.publish_clock) clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  outcome_pub_ = private_nh_.advertise<std_msgs::String>("outcome", 1, true);
  cmd_sub_ = nh_.subscribe(settings_.cmd_vel_topic, 1, &SimRosRobot::on_command, this,
                           ros::TransportHints().tcpNoDelay());
}

SimRosRobot::~SimRosRobot() = default;

void SimRosRobot::on_command(const geometry_msgs::TwistConstPtr& message) {
  const std::lock_guard<std::mutex> lock(command_mutex_);
  command_ = {message->linear.x, message->angular.z};
  if (!command_.is_finite()) {
    ROS_ERROR_STREAM("saferpath_sim_ros: non-finite command on " << cmd_sub_.getTopic() << " replaced by a stop");
    command_ = Command::stop();
  }
  command_time_ = now_;
}

SimRosOutcome SimRosRobot::run(const std::function<bool()>& keep_going) {
  const int index = settings_.trial;
  const std::shared_ptr<const experiment::TrialWorld> shared = experiment::make_trial_world(spec_, index);
  RobotState start;
  start.pose = spec_.start;
  sim::SimRobotOptions options;
  options.physics_step = 1.0 / spec_.physics_rate;
  sim::SimRobot robot(shared->world, spec_.robot, start, options);
  const sim::CameraRenderer renderer(spec_.robot.camera);
  sim::RenderedFrame frame;

  const double dt = options.physics_step;
  const long steps = static_cast<long>(std::ceil(spec_.time_limit / dt));
  const double frame_period = 1.0 / spec_.frame_rate, odom_period = 1.0 / settings_.odom_rate;
  double next_frame = 0.0, next_odom = 0.0;
  double closest = experiment::distance_to_success(spec_, spec_.start.position()), last_progress = 0.0;
  bool success = false;
  double t = 0.0;
  const auto wall_start = std::chrono::steady_clock::now();
  ROS_INFO_STREAM("saferpath_sim_ros: " << settings_.experiment << " trial " << index << " (" << spec_.time_limit
                                        << " s limit) at " << settings_.real_time_factor << "x real time");
  for (long step = 0; step <= steps; ++step) {
    t = step * dt;
    if (!keep_going()) break;
    std::this_thread::sleep_until(wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                   std::chrono::duration<double>(t / settings_.real_time_factor)));
    const double stamp = settings_.publish_clock ? kClockStart + t : ros::Time::now().toSec();
    if (settings_.publish_clock) {
      rosgraph_msgs::Clock clock;
      clock.clock = ros::Time(stamp);
      clock_pub_.publish(clock);
    }
    {
      const std::lock_guard<std::mutex> lock(command_mutex_);
      now_ = t;
    }
    const RobotState& state = robot.state();
    const double remaining = experiment::distance_to_success(spec_, state.pose.position());
    if (remaining <= closest - spec_.progress_distance) {
      closest = remaining;
      last_progress = t;
    }
    if (remaining <= 0.0) {
      success = true;
      last_progress = t;
      break;
    }
    if (step == steps) break;
    if (t + 1e-9 >= next_odom) {
      nav_msgs::Odometry odom;
      odom.header.stamp = ros::Time(stamp);
      odom.header.frame_id = settings_.odom_frame;
      odom.child_frame_id = "base_link";
      odom.pose.pose.position.x = state.pose.x;
      odom.pose.pose.position.y = state.pose.y;
      odom.pose.pose.orientation.z = std::sin(0.5 * state.pose.theta);
      odom.pose.pose.orientation.w = std::cos(0.5 * state.pose.theta);
      odom.twist.twist.linear.x = state.v;
      odom.twist.twist.angular.z = state.omega;
      odom_pub_.publish(odom);
      next_odom += odom_period;
    }
    if (t + 1e-9 >= next_frame) {
      renderer.render(shared->world, state.pose, frame);
      // Depth first: the navigation node pairs it with the camera frame of the same stamp.
      if (depth_pub_) depth_pub_.publish(image_from_depth(frame.depth, settings_.camera_frame, stamp));
      image_pub_.publish(image_from_mat(frame.rgb, "rgb8", settings_.camera_frame, stamp));
      next_frame += frame_period;
    }
    Command command;
    {
      const std::lock_guard<std::mutex> lock(command_mutex_);
      command = command_time_ >= 0.0 && t - command_time_ <= settings_.cmd_timeout ? command_ : Command::stop();
    }
    robot.step(command);
  }
  SimRosOutcome out;
  out.time = t;
  out.collisions = robot.collision_count();
  out.path_length = robot.path_length();
  const double last_contact = robot.collisions().empty() ? -1.0 : robot.collisions().back().time;
  out.outcome = experiment::outcome_name(
      experiment::classify_outcome(success, robot.in_contact(), last_contact, last_progress, t, spec_.stuck_time));
  std_msgs::String message;
  message.data = out.outcome;
  outcome_pub_.publish(message);
  ROS_INFO_STREAM("saferpath_sim_ros: " << out.outcome << " after " << out.time << " s simulated, " << out.collisions
                                        << " contact(s), " << out.path_length << " m");
  return out;
}

}  // namespace saferpath::ros1
