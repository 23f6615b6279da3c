// saferpath_ros and saferpath_sim_ros on a real rosmaster (docs/ros.md, "Tests"): commands are
// finite and within the robot's limits; stale input and shutdown give a zero twist; ROS
// parameters are validated like file keys; the smoke corridor is reached with the loop closed
// over ROS.
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <opencv2/imgcodecs.hpp>
#include <ros/ros.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_msgs/String.h>

#include "ros_processes.h"
#include "saferpath/pipeline_document.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/ros/message_conversion.h"

namespace saferpath {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string source(const std::string& relative) { return std::string(SAFERPATH_SOURCE_DIR) + "/" + relative; }
const std::string kNode = std::string(SAFERPATH_BUILD_BIN_DIR) + "/saferpath_ros";
const std::string kSim = std::string(SAFERPATH_BUILD_BIN_DIR) + "/saferpath_sim_ros";

fs::path work_dir() {
  const fs::path dir = fs::temp_directory_path() / ("saferpath_ros_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// One rosmaster per test process, and this process as a ROS node on it.
class RosEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    master_.emplace(work_dir().string());
    ros::init(ros::M_string{}, "saferpath_ros_test", ros::init_options::AnonymousName | ros::init_options::NoSigintHandler);
    ros::start();
    spinner_.emplace(2);
    spinner_->start();
  }
  void TearDown() override {
    spinner_->stop();
    ros::shutdown();
    master_.reset();
  }

 private:
  std::optional<test::RosMaster> master_;
  std::optional<ros::AsyncSpinner> spinner_;
};
[[maybe_unused]] const auto* const kEnvironment = ::testing::AddGlobalTestEnvironment(new RosEnvironment);

// Every twist received, with its arrival time.
struct TwistLog {
  std::mutex mutex;
  std::vector<std::pair<Clock::time_point, geometry_msgs::Twist>> twists;
  void add(const geometry_msgs::Twist& t) {
    const std::lock_guard<std::mutex> lock(mutex);
    twists.emplace_back(Clock::now(), t);
  }
  std::vector<std::pair<Clock::time_point, geometry_msgs::Twist>> since(Clock::time_point t) {
    const std::lock_guard<std::mutex> lock(mutex);
    std::vector<std::pair<Clock::time_point, geometry_msgs::Twist>> out;
    for (const auto& e : twists)
      if (e.first >= t) out.push_back(e);
    return out;
  }
  std::size_t size() {
    const std::lock_guard<std::mutex> lock(mutex);
    return twists.size();
  }
};

bool is_zero(const geometry_msgs::Twist& t) {
  return t.linear.x == 0.0 && t.linear.y == 0.0 && t.linear.z == 0.0 && t.angular.x == 0.0 && t.angular.y == 0.0 &&
         t.angular.z == 0.0;
}

// Waits up to `seconds` for `done`.
template <class Condition>
bool eventually(double seconds, Condition done) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return done();
}

// Publishes a camera at `rate` Hz and odometry (the robot standing at the origin) at 20 Hz from a
// thread, each switchable.
class FakeRobot {
 public:
  FakeRobot(const std::string& prefix, const cv::Mat& rgb, bool compressed) : rgb_(rgb), compressed_(compressed) {
    ros::NodeHandle nh;
    if (compressed)
      image_pub_ = nh.advertise<sensor_msgs::CompressedImage>(prefix + "/image/compressed", 1);
    else
      image_pub_ = nh.advertise<sensor_msgs::Image>(prefix + "/image", 1);
    odom_pub_ = nh.advertise<nav_msgs::Odometry>(prefix + "/odom", 10);
    thread_ = std::thread([this] { loop(); });
  }
  ~FakeRobot() {
    stop_ = true;
    thread_.join();
  }
  std::atomic<bool> camera{true}, odometry{true};

 private:
  void loop() {
    sensor_msgs::Image image = ros1::image_from_mat(rgb_, "rgb8", "camera", 0.0);
    sensor_msgs::CompressedImage packed;
    packed.format = "jpeg";
    cv::imencode(".jpg", rgb_, packed.data);  // the channel order does not matter to this test
    long tick = 0;
    while (!stop_) {
      const ros::Time now = ros::Time::now();
      if (odometry) {
        nav_msgs::Odometry o;
        o.header.stamp = now;
        o.header.frame_id = "odom_test";
        o.pose.pose.orientation.w = 1.0;
        odom_pub_.publish(o);
      }
      if (camera && tick % 4 == 0) {  // 5 Hz
        if (compressed_) {
          packed.header.stamp = now;
          image_pub_.publish(packed);
        } else {
          image.header.stamp = now;
          image_pub_.publish(image);
        }
      }
      ++tick;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  cv::Mat rgb_;
  bool compressed_;
  ros::Publisher image_pub_, odom_pub_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// The minimal pipeline's robot (limits and camera size).
RobotDescription minimal_robot() {
  PluginRegistry registry(Logger(LogLevel::kOff));
  return load_pipeline_document(source("configs/pipelines/minimal.yaml"), {}, registry).robot;
}

std::vector<std::string> node_command(const std::string& name, const std::string& prefix,
                                      const std::vector<std::string>& extra) {
  std::vector<std::string> argv{kNode,
                                "__name:=" + name,
                                "_config:=" + source("configs/pipelines/minimal.yaml"),
                                "_image_topic:=" + prefix + "/image",
                                "_odom_topic:=" + prefix + "/odom",
                                "_cmd_vel_topic:=" + prefix + "/cmd_vel",
                                "_reached_goal_topic:=" + prefix + "/reached_goal",
                                "_control_rate:=20",
                                "_input_timeout:=0.5"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

TEST(RosNode, CommandsAreFiniteWithinLimitsAndStaleInputOrShutdownGiveAZeroTwist) {
  const RobotDescription robot = minimal_robot();
  const cv::Mat rgb(robot.camera.height(), robot.camera.width(), CV_8UC3, cv::Scalar(90, 120, 150));
  ros::NodeHandle nh;
  TwistLog twists;
  auto cmd_sub = nh.subscribe<geometry_msgs::Twist>("/a/cmd_vel", 100, [&](const geometry_msgs::Twist::ConstPtr& m) {
    twists.add(*m);
  });
  std::mutex mutex;
  std::optional<nav_msgs::Path> trajectory;
  std::optional<std::string> decision;
  std::optional<std::vector<double>> timings, latency;
  std::optional<std::string> overlay_encoding;
  auto path_sub = nh.subscribe<nav_msgs::Path>("/nav_a/trajectory", 5, [&](const nav_msgs::Path::ConstPtr& m) {
    const std::lock_guard<std::mutex> lock(mutex);
    trajectory = *m;
  });
  auto decision_sub = nh.subscribe<std_msgs::String>("/nav_a/decision", 5, [&](const std_msgs::String::ConstPtr& m) {
    const std::lock_guard<std::mutex> lock(mutex);
    decision = m->data;
  });
  auto timings_sub =
      nh.subscribe<std_msgs::Float64MultiArray>("/nav_a/timings", 5, [&](const std_msgs::Float64MultiArray::ConstPtr& m) {
        const std::lock_guard<std::mutex> lock(mutex);
        timings = m->data;
      });
  auto latency_sub =
      nh.subscribe<std_msgs::Float64MultiArray>("/nav_a/latency", 5, [&](const std_msgs::Float64MultiArray::ConstPtr& m) {
        const std::lock_guard<std::mutex> lock(mutex);
        latency = m->data;
      });
  auto overlay_sub = nh.subscribe<sensor_msgs::Image>("/nav_a/overlay", 1, [&](const sensor_msgs::Image::ConstPtr& m) {
    const std::lock_guard<std::mutex> lock(mutex);
    overlay_encoding = m->encoding;
  });
  const fs::path log = work_dir() / "nav_a.log";
  test::ChildProcess node(node_command("nav_a", "/a", {}), log.string());
  FakeRobot fake("/a", rgb, false);

  // Moving commands from the fixed route, all finite and within the robot's limits.
  ASSERT_TRUE(eventually(20.0, [&] {
    for (const auto& e : twists.since(Clock::time_point{}))
      if (e.second.linear.x > 0.05) return true;
    return false;
  })) << node.log_text();
  std::this_thread::sleep_for(std::chrono::seconds(1));
  for (const auto& e : twists.since(Clock::time_point{})) {
    const geometry_msgs::Twist& t = e.second;
    ASSERT_TRUE(std::isfinite(t.linear.x) && std::isfinite(t.angular.z));
    EXPECT_GE(t.linear.x, robot.min_linear_velocity);
    EXPECT_LE(t.linear.x, robot.max_linear_velocity);
    EXPECT_LE(std::abs(t.angular.z), robot.max_angular_velocity);
    EXPECT_EQ(t.linear.y, 0.0);
  }
  {
    const std::lock_guard<std::mutex> lock(mutex);
    ASSERT_TRUE(trajectory && decision && timings && latency && overlay_encoding) << node.log_text();
    EXPECT_EQ(trajectory->header.frame_id, "odom_test");  // the odometry's frame
    EXPECT_FALSE(trajectory->poses.empty());
    EXPECT_EQ(decision->rfind("track", 0), 0u) << *decision;
    EXPECT_EQ(timings->size(), 6u);
    ASSERT_EQ(latency->size(), 2u);
    EXPECT_GT((*latency)[1], 0.0);
    EXPECT_LT((*latency)[1], 1000.0);
    EXPECT_EQ(*overlay_encoding, "bgr8");
  }

  // The camera stops: zero twists within input_timeout (0.5 s) plus a tick, and from then on.
  const auto zero_within = [&](const char* what) {
    const auto cut = Clock::now();
    std::this_thread::sleep_for(std::chrono::milliseconds(1200));
    std::optional<double> first_zero;
    bool moving_after = false;
    for (const auto& e : twists.since(cut)) {
      const double t = std::chrono::duration<double>(e.first - cut).count();
      if (is_zero(e.second) && !first_zero) first_zero = t;
      if (!is_zero(e.second) && first_zero) moving_after = true;
    }
    ASSERT_TRUE(first_zero.has_value()) << what;
    EXPECT_LT(*first_zero, 0.5 + 0.05 + 0.25) << what;
    EXPECT_FALSE(moving_after) << what;
  };
  fake.camera = false;
  zero_within("camera stopped");
  fake.camera = true;
  const auto resumed = Clock::now();
  EXPECT_TRUE(eventually(3.0, [&] {
    for (const auto& e : twists.since(resumed))
      if (!is_zero(e.second)) return true;
    return false;
  }));
  fake.odometry = false;
  zero_within("odometry stopped");
  fake.odometry = true;
  const auto again = Clock::now();
  ASSERT_TRUE(eventually(3.0, [&] {
    for (const auto& e : twists.since(again))
      if (!is_zero(e.second)) return true;
    return false;
  }));

  // Shutdown while moving: the last word is a zero twist.
  node.signal(SIGINT);
  const std::optional<int> status = node.wait_for(10.0);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 0) << node.log_text();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto all = twists.since(Clock::time_point{});
  ASSERT_FALSE(all.empty());
  EXPECT_TRUE(is_zero(all.back().second));
  EXPECT_NE(node.log_text().find("stopped with a zero twist"), std::string::npos);
  EXPECT_NE(node.log_text().find("0 undecodable"), std::string::npos) << node.log_text();
}

TEST(RosNode, CompressedImagesDriveTheNodeToo) {
  const RobotDescription robot = minimal_robot();
  const cv::Mat rgb(robot.camera.height(), robot.camera.width(), CV_8UC3, cv::Scalar(90, 120, 150));
  ros::NodeHandle nh;
  TwistLog twists;
  auto cmd_sub = nh.subscribe<geometry_msgs::Twist>("/b/cmd_vel", 100, [&](const geometry_msgs::Twist::ConstPtr& m) {
    twists.add(*m);
  });
  test::ChildProcess node(node_command("nav_b", "/b", {"_image_transport:=compressed"}),
                          (work_dir() / "nav_b.log").string());
  FakeRobot fake("/b", rgb, true);
  EXPECT_TRUE(eventually(20.0, [&] {
    for (const auto& e : twists.since(Clock::time_point{}))
      if (e.second.linear.x > 0.05) return true;
    return false;
  })) << node.log_text();
  node.signal(SIGINT);
  EXPECT_EQ(node.wait_for(10.0).value_or(-1), 0);
}

// Runs the node with `extra` parameters and returns its exit status and output.
std::pair<int, std::string> failing_node(const std::string& name, const std::vector<std::string>& extra) {
  std::vector<std::string> argv{kNode, "__name:=" + name};
  argv.insert(argv.end(), extra.begin(), extra.end());
  test::ChildProcess node(argv, (work_dir() / (name + ".log")).string());
  const int status = node.wait_for(30.0).value_or(-1);
  return {status, node.log_text()};
}

TEST(RosNode, ParametersAreValidatedLikeTheSameKeysInAFile) {
  const std::string minimal = "_config:=" + source("configs/pipelines/minimal.yaml");
  auto [code, text] = failing_node("bad_rate", {minimal, "_control_rate:=-1"});
  EXPECT_EQ(code, 2) << text;
  EXPECT_NE(text.find("ROS parameter /bad_rate/control_rate"), std::string::npos) << text;
  EXPECT_NE(text.find("ros.control_rate = '-1'"), std::string::npos) << text;
  EXPECT_NE(text.find("must be in (0, 1000]"), std::string::npos) << text;

  std::tie(code, text) = failing_node("bad_name", {minimal, "_image_topc:=/camera"});
  EXPECT_EQ(code, 2) << text;
  EXPECT_NE(text.find("did you mean ~image_topic?"), std::string::npos) << text;

  std::tie(code, text) = failing_node("bad_enum", {minimal, "_image_transport:=theora"});
  EXPECT_EQ(code, 2) << text;
  EXPECT_NE(text.find("ros.image_transport = 'theora'"), std::string::npos) << text;

  std::tie(code, text) = failing_node("no_config", {});
  EXPECT_EQ(code, 2) << text;
  EXPECT_NE(text.find("give ~config"), std::string::npos) << text;

  // An error in the file itself: its file and line, as `saferpath validate` says.
  const fs::path file = work_dir() / "typo.yaml";
  std::ofstream(file) << "extends: " << source("configs/pipelines/minimal.yaml") << "\npipeline:\n  decision_timeout: -2\n";
  std::tie(code, text) = failing_node("bad_file", {"_config:=" + file.string()});
  EXPECT_EQ(code, 2) << text;
  EXPECT_NE(text.find(file.string() + ":3"), std::string::npos) << text;
  EXPECT_NE(text.find("pipeline.decision_timeout"), std::string::npos) << text;

  // ~set overrides, as --set: a bad one is named.
  std::tie(code, text) = failing_node("bad_set", {minimal, "_set:=pipeline.refiner=no_such_refiner"});
  EXPECT_EQ(code, 2) << text;
  EXPECT_NE(text.find("no_such_refiner"), std::string::npos) << text;
}

TEST(RosLoop, TheSmokeCorridorIsReachedWithTheLoopClosedOverRos) {
  ros::param::set("/use_sim_time", true);
  const std::string experiment = source("configs/experiments/smoke_corridor.yaml");
  test::ChildProcess sim({kSim, "__name:=sim_c", "_experiment:=" + experiment, "_trial:=0", "_real_time_factor:=3",
                          "_publish_clock:=true", "_image_topic:=/c/image", "_depth_topic:=/c/depth",
                          "_odom_topic:=/c/odom", "_cmd_vel_topic:=/c/cmd_vel"},
                         (work_dir() / "sim_c.log").string());
  test::ChildProcess node({kNode, "__name:=nav_c", "_experiment:=" + experiment, "_method:=saferpath", "_trial:=0",
                           "_image_topic:=/c/image", "_depth_topic:=/c/depth", "_odom_topic:=/c/odom",
                           "_cmd_vel_topic:=/c/cmd_vel", "_reached_goal_topic:=/c/reached_goal"},
                          (work_dir() / "nav_c.log").string());
  const std::optional<int> status = sim.wait_for(150.0);
  ros::param::del("/use_sim_time");
  node.signal(SIGINT);
  node.wait_for(10.0);
  ASSERT_TRUE(status.has_value()) << sim.log_text();
  EXPECT_EQ(*status, 0) << sim.log_text() << "\n--- node:\n" << node.log_text();
  EXPECT_NE(sim.log_text().find("success after"), std::string::npos) << sim.log_text();
}

}  // namespace
}  // namespace saferpath
