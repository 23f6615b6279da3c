#include "saferpath/ros/navigation_node.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <opencv2/imgproc.hpp>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_msgs/String.h>

#include "saferpath/frame_overlay.h"
#include "saferpath/ros/message_conversion.h"

namespace saferpath::ros1 {
namespace {

using SteadyClock = std::chrono::steady_clock;

// How far past its last message the odometry is extrapolated for a frame's stamp, and how much
// of it is kept.
constexpr double kOdometryExtrapolation = 0.1;  // s
constexpr double kOdometrySpan = 2.0;           // s

double ms_since(SteadyClock::time_point start) {
  return std::chrono::duration<double, std::milli>(SteadyClock::now() - start).count();
}

double stamp_or(const ros::Time& stamp, double fallback) { return stamp.isZero() ? fallback : stamp.toSec(); }

// A Float64MultiArray whose one dimension is labelled with the values' names.
std_msgs::Float64MultiArray labelled(const std::string& labels, std::vector<double> values) {
  std_msgs::Float64MultiArray m;
  m.layout.dim.resize(1);
  m.layout.dim[0].label = labels;
  m.layout.dim[0].size = static_cast<std::uint32_t>(values.size());
  m.layout.dim[0].stride = static_cast<std::uint32_t>(values.size());
  m.data = std::move(values);
  return m;
}

}  // namespace

NavigationNode::NavigationNode(const NodeSetup& setup, const PluginRegistry& registry, Logger logger,
                               ros::NodeHandle nh, ros::NodeHandle private_nh)
    : settings_(setup.settings),
      logger_(logger.child("ros")),
      pipeline_(setup.pipeline, setup.robot, registry, logger, setup.seed, setup.mission, TimeLimits::kEnforced),
      nh_(nh),
      private_nh_(private_nh),
      odometry_history_(kOdometrySpan) {
  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>(settings_.cmd_vel_topic, 1);
  guidance_pub_ = private_nh_.advertise<nav_msgs::Path>("guidance", 1);
  trajectory_pub_ = private_nh_.advertise<nav_msgs::Path>("trajectory", 1);
  overlay_pub_ = private_nh_.advertise<sensor_msgs::Image>("overlay", 1);
  decision_pub_ = private_nh_.advertise<std_msgs::String>("decision", 10);
  timings_pub_ = private_nh_.advertise<std_msgs::Float64MultiArray>("timings", 10);
  latency_pub_ = private_nh_.advertise<std_msgs::Float64MultiArray>("latency", 10);
  if (!settings_.reached_goal_topic.empty())
    goal_pub_ = nh_.advertise<std_msgs::Bool>(settings_.reached_goal_topic, 1);
  if (!settings_.score_map_topic.empty())
    score_map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>(settings_.score_map_topic, 1);

  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  if (settings_.image_transport == ImageTransport::kCompressed)
    image_sub_ = nh_.subscribe(settings_.image_topic + "/compressed", 1, &NavigationNode::on_compressed, this, hints);
  else
    image_sub_ = nh_.subscribe(settings_.image_topic, 1, &NavigationNode::on_image, this, hints);
  odom_sub_ = nh_.subscribe(settings_.odom_topic, 10, &NavigationNode::on_odometry, this, hints);
  if (!settings_.depth_topic.empty())
    depth_sub_ = nh_.subscribe(settings_.depth_topic, 2, &NavigationNode::on_depth, this, hints);

  const auto& names = pipeline_.plugin_names();
  ROS_INFO_STREAM("saferpath_ros: " << setup.source << ": guidance=" << names[0] << " mapper=" << names[1]
                                    << " refiner=" << names[2] << " supervisor=" << names[3] << " tracker=" << names[4]
                                    << "; camera " << image_sub_.getTopic() << ", odometry " << odom_sub_.getTopic()
                                    << (depth_sub_ ? ", depth " + depth_sub_.getTopic() : std::string())
                                    << "; commands on " << cmd_pub_.getTopic() << " at " << settings_.control_rate
                                    << " Hz");
  planning_thread_ = std::thread([this] { planning_loop(); });
  control_thread_ = std::thread([this] { control_loop(); });
}

NavigationNode::~NavigationNode() { stop(); }

void NavigationNode::stop() {
  {
    const std::lock_guard<std::mutex> lock(stop_mutex_);
    if (stopped_) return;
    stopped_ = true;
    stopping_ = true;
  }
  stop_requested_.notify_all();
  {
    // The planning thread tests stopping_ under input_mutex_: taking it here means it either
    // sees the flag or is already waiting for the notification below (no lost wake-up).
    const std::lock_guard<std::mutex> lock(input_mutex_);
  }
  input_changed_.notify_all();
  if (control_thread_.joinable()) control_thread_.join();
  if (planning_thread_.joinable()) planning_thread_.join();
  // The last word is a stop, repeated so that it is delivered before the node goes.
  for (int i = 0; i < 3; ++i) {
    cmd_pub_.publish(twist_from_command(Command::stop()));
    std::this_thread::sleep_for(std::chrono::milliseconds(70));
  }
  Counters c;
  {
    const std::lock_guard<std::mutex> lock(input_mutex_);
    c = counters_;
  }
  ROS_INFO_STREAM("saferpath_ros: stopped with a zero twist on " << cmd_pub_.getTopic() << "; " << c.frames_received
                  << " camera frames received (" << c.bad_frames << " undecodable), " << c.frames_planned
                  << " planned, " << c.frames_dropped << " dropped while the planner was busy; " << c.commands
                  << " commands, " << c.stale_stops << " of them zero for stale input");
}

std::string NavigationNode::odom_frame_id() const {
  if (!settings_.odom_frame.empty()) return settings_.odom_frame;
  const std::lock_guard<std::mutex> lock(input_mutex_);
  return odometry_frame_.empty() ? "odom" : odometry_frame_;
}

void NavigationNode::accept_frame(cv::Mat rgb, const ros::Time& stamp) {
  const double now = ros::Time::now().toSec();
  const cv::Size camera(pipeline_.robot().camera.width(), pipeline_.robot().camera.height());
  if (rgb.size() != camera) {
    bool warn = false;
    {
      const std::lock_guard<std::mutex> lock(input_mutex_);
      warn = !warned_size_;
      warned_size_ = true;
    }
    if (warn)
      ROS_WARN_STREAM("saferpath_ros: camera frames are " << rgb.cols << "x" << rgb.rows << ", the robot's camera "
                                                          << camera.width << "x" << camera.height
                                                          << ": resizing every frame (its intrinsics are for that size)");
    cv::resize(rgb, rgb, camera, 0, 0, rgb.cols > camera.width ? cv::INTER_AREA : cv::INTER_LINEAR);
  }
  {
    const std::lock_guard<std::mutex> lock(input_mutex_);
    if (pending_) ++counters_.frames_dropped;
    pending_ = Frame{std::move(rgb), stamp_or(stamp, now), now, SteadyClock::now()};
    have_image_ = true;
    last_image_ = now;
    ++counters_.frames_received;
  }
  input_changed_.notify_all();
}

void NavigationNode::on_image(const sensor_msgs::ImageConstPtr& message) {
  accept_decoded([&] { return rgb_from_image(*message); }, message->header.stamp);
}

void NavigationNode::on_compressed(const sensor_msgs::CompressedImageConstPtr& message) {
  accept_decoded([&] { return rgb_from_compressed(*message); }, message->header.stamp);
}

void NavigationNode::accept_decoded(const std::function<cv::Mat()>& decode, const ros::Time& stamp) {
  try {
    accept_frame(decode(), stamp);
  } catch (const std::exception& e) {
    {
      const std::lock_guard<std::mutex> lock(input_mutex_);
      ++counters_.bad_frames;
    }
    ROS_WARN_STREAM_THROTTLE(2.0, "saferpath_ros: camera frame on " << image_sub_.getTopic() << " ignored: " << e.what());
  }
}

void NavigationNode::on_odometry(const nav_msgs::OdometryConstPtr& message) {
  const double now = ros::Time::now().toSec();
  const RobotState state = state_from_odometry(*message, now);
  if (!state.is_finite()) {
    ROS_WARN_STREAM_THROTTLE(2.0, "saferpath_ros: non-finite odometry on " << odom_sub_.getTopic() << " ignored");
    return;
  }
  RobotState stamped = state;
  stamped.time = stamp_or(message->header.stamp, now);
  const std::lock_guard<std::mutex> lock(input_mutex_);
  odometry_ = state;
  odometry_history_.add(stamped);
  odometry_frame_ = message->header.frame_id;
  have_odom_ = true;
  last_odom_ = now;
}

void NavigationNode::on_depth(const sensor_msgs::ImageConstPtr& message) {
  cv::Mat depth;
  try {
    depth = depth_from_image(*message);
  } catch (const std::exception& e) {
    ROS_WARN_STREAM_THROTTLE(2.0, "saferpath_ros: depth image on " << depth_sub_.getTopic() << " ignored: " << e.what());
    return;
  }
  const cv::Size camera(pipeline_.robot().camera.width(), pipeline_.robot().camera.height());
  if (depth.size() != camera) cv::resize(depth, depth, camera, 0, 0, cv::INTER_NEAREST);
  {
    const std::lock_guard<std::mutex> lock(input_mutex_);
    depth_ = std::move(depth);
    depth_stamp_ = stamp_or(message->header.stamp, ros::Time::now().toSec());
    have_depth_ = true;
  }
  input_changed_.notify_all();
}

void NavigationNode::planning_loop() {
  std::uint64_t sequence = 0;
  std::optional<SteadyClock::time_point> last_plan;
  while (!stopping_) {
    Frame frame;
    RobotState state;
    cv::Mat depth;
    {
      std::unique_lock<std::mutex> lock(input_mutex_);
      input_changed_.wait(lock, [this] { return stopping_ || pending_.has_value(); });
      if (stopping_) return;
      if (settings_.max_plan_rate > 0.0 && last_plan) {
        const auto due = *last_plan + std::chrono::duration_cast<SteadyClock::duration>(
                                          std::chrono::duration<double>(1.0 / settings_.max_plan_rate));
        if (input_changed_.wait_until(lock, due, [this] { return stopping_.load(); })) return;
      }
      frame = std::move(*pending_);
      pending_.reset();
      // A depth image of the same capture may still be on its way: wait for it a little.
      if (!settings_.depth_topic.empty()) {
        const auto paired = [&] {
          return stopping_ || (have_depth_ && std::abs(depth_stamp_ - frame.stamp) <= settings_.depth_sync_tolerance);
        };
        input_changed_.wait_for(lock, std::chrono::milliseconds(100), paired);
        if (stopping_) return;
        if (have_depth_ && std::abs(depth_stamp_ - frame.stamp) <= settings_.depth_sync_tolerance) depth = depth_;
      }
      if (!have_odom_ || frame.arrival - last_odom_ > settings_.input_timeout) continue;  // control stops
      // The state at capture: the odometry interpolated at the frame's stamp, when the stamps
      // of both share a clock; else the latest odometry.
      state = odometry_;
      RobotState at_capture;
      if (odometry_history_.at(frame.stamp, kOdometryExtrapolation, at_capture)) {
        state.pose = at_capture.pose;
        state.v = at_capture.v;
        state.omega = at_capture.omega;
      } else if (!warned_stamps_) {
        warned_stamps_ = true;
        ROS_WARN_STREAM("saferpath_ros: the camera stamp " << frame.stamp << " s is not within the odometry's stamps "
                        "(another clock?): frames take the latest odometry as their state (logged once)");
      }
    }
    if (!settings_.depth_topic.empty() && depth.empty() && !warned_depth_) {
      warned_depth_ = true;
      ROS_WARN_STREAM("saferpath_ros: no depth image within " << settings_.depth_sync_tolerance << " s of the frame at "
                                                              << frame.stamp << " on " << depth_sub_.getTopic()
                                                              << "; planning it without depth (logged once)");
    }
    last_plan = SteadyClock::now();
    Observation obs;
    obs.sequence = sequence++;
    obs.time = frame.arrival;
    obs.rgb = frame.rgb;
    obs.depth = depth;
    obs.state = state;
    obs.state.time = frame.arrival;
    {
      // Before on_frame(): a control tick may use the new decision before on_frame() returns.
      const std::lock_guard<std::mutex> lock(input_mutex_);
      planned_sequence_ = obs.sequence;
      planned_arrival_wall_ = frame.arrival_wall;
      planned_any_ = true;
    }
    const FrameReport& report = pipeline_.on_frame(obs);
    {
      const std::lock_guard<std::mutex> lock(input_mutex_);
      ++counters_.frames_planned;
    }
    publish_frame(obs, report);
  }
}

void NavigationNode::publish_frame(const Observation& obs, const FrameReport& report) {
  const std::string frame_id = odom_frame_id();
  const double stamp = obs.time;
  if (!report.guidance.trajectory.empty() && report.guidance.trajectory.is_finite())
    guidance_pub_.publish(path_from_trajectory(report.guidance.trajectory, frame_id, stamp));
  if (report.decision.action == Decision::Action::kTrack)
    trajectory_pub_.publish(path_from_trajectory(report.decision.trajectory, frame_id, stamp));
  std_msgs::String decision;
  decision.data = std::string(to_string(report.decision.action)) + ": " + report.decision.reason;
  decision_pub_.publish(decision);
  if (goal_pub_) {
    std_msgs::Bool reached;
    reached.data = report.guidance.goal_reached;
    goal_pub_.publish(reached);
  }
  double frame_ms = 0.0;
  std::vector<double> values{static_cast<double>(obs.sequence)};
  for (std::size_t s = 0; s < 4; ++s) {
    values.push_back(1e3 * report.seconds[s]);
    frame_ms += 1e3 * report.seconds[s];
  }
  values.push_back(frame_ms);
  timings_pub_.publish(
      labelled("frame,guidance_ms,mapper_ms,refiner_ms,supervisor_ms,frame_ms", std::move(values)));
  if (score_map_pub_ && report.field && score_map_pub_.getNumSubscribers() > 0)
    score_map_pub_.publish(occupancy_from_field(*report.field, obs.state.pose, settings_.score_map_cells,
                                                settings_.score_map_resolution, frame_id, stamp));
  if (settings_.publish_overlay && overlay_pub_.getNumSubscribers() > 0) {
    try {
      overlay_pub_.publish(image_from_mat(
          draw_frame_overlay(obs.rgb, pipeline_.robot().camera, pipeline_.robot(), report), "bgr8", frame_id, stamp));
    } catch (const std::exception& e) {
      ROS_WARN_STREAM_THROTTLE(5.0, "saferpath_ros: overlay not drawn: " << e.what());
    }
  }
}

void NavigationNode::control_loop() {
  const double period = 1.0 / settings_.control_rate;
  double next = ros::Time::now().toSec();
  while (!stopping_) {
    double now = ros::Time::now().toSec();
    if (now < next && !ros::Time::isSimTime() && next - now > 1e-4) {
      // Real time: sleep until the tick (woken at once by stop()).
      std::unique_lock<std::mutex> lock(stop_mutex_);
      stop_requested_.wait_for(lock, std::chrono::duration<double>(next - now), [this] { return stopping_.load(); });
      continue;
    }
    if (now < next) {
      // Simulated time may run faster or slower than the wall clock: look again shortly.
      std::unique_lock<std::mutex> lock(stop_mutex_);
      stop_requested_.wait_for(lock, std::chrono::milliseconds(1), [this] { return stopping_.load(); });
      continue;
    }
    control_tick(now);
    next += period;
    if (next < now) next = now + period;  // a late tick: no burst to catch up
  }
}

void NavigationNode::control_tick(double now) {
  RobotState state;
  std::string stale, kind;  // why the input is stale (empty: fresh), and which input
  {
    const std::lock_guard<std::mutex> lock(input_mutex_);
    std::ostringstream why;
    if (now <= 0.0) {
      kind = "clock";
      why << "no clock yet (use_sim_time is set and nothing publishes /clock)";
    } else if (!have_odom_) {
      kind = "odometry";
      why << "no odometry yet on " << odom_sub_.getTopic();
    } else if (now - last_odom_ > settings_.input_timeout) {
      kind = "odometry";
      why << "no odometry for " << now - last_odom_ << " s on " << odom_sub_.getTopic() << " (input_timeout "
          << settings_.input_timeout << " s)";
    } else if (!have_image_) {
      kind = "camera";
      why << "no camera frame yet on " << image_sub_.getTopic();
    } else if (now - last_image_ > settings_.input_timeout) {
      kind = "camera";
      why << "no camera frame for " << now - last_image_ << " s on " << image_sub_.getTopic() << " (input_timeout "
          << settings_.input_timeout << " s)";
    }
    stale = why.str();
    state = odometry_;
  }
  Command command = Command::stop();
  if (stale.empty()) {
    state.time = now;
    const ControlReport c = pipeline_.on_control(state);
    command = c.command;
    if (c.from_frame && (!latency_any_ || c.frame != latency_reported_)) report_latency(c.frame);
  }
  if (!command.is_finite()) command = Command::stop();  // the pipeline never gives one; belt and braces
  cmd_pub_.publish(twist_from_command(command));
  {
    const std::lock_guard<std::mutex> lock(input_mutex_);
    ++counters_.commands;
    if (!stale.empty()) ++counters_.stale_stops;
  }
  // Say why the robot stops once per change of the stale input, not every tick.
  if (kind != stale_kind_) {
    if (!stale.empty()) ROS_WARN_STREAM("saferpath_ros: zero velocity: " << stale);
    else ROS_INFO_STREAM("saferpath_ros: camera and odometry fresh again");
  }
  stale_kind_ = kind;
}

void NavigationNode::report_latency(std::uint64_t frame) {
  latency_reported_ = frame;
  latency_any_ = true;
  SteadyClock::time_point arrival;
  {
    const std::lock_guard<std::mutex> lock(input_mutex_);
    if (!planned_any_ || planned_sequence_ != frame) return;  // a newer frame was planned meanwhile
    arrival = planned_arrival_wall_;
  }
  latency_pub_.publish(labelled("frame,image_to_command_ms", {static_cast<double>(frame), ms_since(arrival)}));
}

}  // namespace saferpath::ros1
