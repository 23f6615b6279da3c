// saferpath_ros end to end: from a camera image's arrival at the node to the first velocity
// command that follows its decision (the node's ~latency topic), on a real rosmaster, for the
// minimal pipeline and the NoMaD fixture pipeline (NoMaD + Depth-Anything-V2 + TSM + MP-SVES +
// Emergency Indicator + MPC with the tests' xtiny random-weight graphs), at two control rates.
// The figure includes the wait for the next control tick (0 ... 1/rate). One image at a time:
// the next is sent once the previous one's command is out, after a random pause (so images
// arrive at every phase of the control loop).
//   build/bench/bench_ros_latency --benchmark_min_time=10
// Counters: p50_ms / p95_ms of the node's figure; sent_to_report_ms (from this program's
// publish() to the report's arrival: adds both transports).
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>
#include <nav_msgs/Odometry.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Float64MultiArray.h>

#include "../tests/ros/ros_processes.h"
#include "saferpath/ros/message_conversion.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string source(const std::string& relative) { return std::string(SAFERPATH_SOURCE_DIR) + "/" + relative; }

// One master and this process as a node, for every benchmark of the run.
void ensure_ros() {
  static std::optional<saferpath::test::RosMaster> master;
  static std::optional<ros::AsyncSpinner> spinner;
  if (master) return;
  const fs::path work = fs::temp_directory_path() / "saferpath_ros_latency_bench";
  fs::create_directories(work);
  master.emplace(work.string());
  ros::init(ros::M_string{}, "saferpath_latency_bench", ros::init_options::AnonymousName | ros::init_options::NoSigintHandler);
  ros::start();
  spinner.emplace(2);
  spinner->start();
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// range(0): 0 minimal pipeline, 1 NoMaD fixture pipeline; range(1): control rate (Hz).
void BM_ImageToFirstCommand(benchmark::State& state) {
  ensure_ros();
  const bool nomad = state.range(0) == 1;
  const int rate = static_cast<int>(state.range(1));
  const std::string prefix = "/bench" + std::to_string(state.range(0)) + "_" + std::to_string(rate);
  const std::string name = "saferpath_bench" + std::to_string(state.range(0)) + "_" + std::to_string(rate);
  const std::string fixtures = source("tests/fixtures/models");
  std::vector<std::string> argv{std::string(SAFERPATH_BUILD_BIN_DIR) + "/saferpath_ros", "__name:=" + name,
                                "_image_topic:=" + prefix + "/image", "_odom_topic:=" + prefix + "/odom",
                                "_cmd_vel_topic:=" + prefix + "/cmd_vel", "_reached_goal_topic:=" + prefix + "/goal",
                                "_control_rate:=" + std::to_string(rate)};
  if (nomad) {
    argv.push_back("_config:=" + source("configs/pipelines/nomad.yaml"));
    // roscpp's command line gives one string per private parameter: several overrides go on the
    // parameter server as a list (as a launch file's rosparam does), set before the node starts.
    ros::param::set("/" + name + "/set",
                    std::vector<std::string>{"pipeline.guidance.model_dir=" + fixtures + "/nomad",
                                             "pipeline.guidance.mode=explore",
                                             "pipeline.mapper.depth.model=" + fixtures + "/depth_anything_v2/model.onnx",
                                             "pipeline.mapper.depth.input_size=56", "robot.camera.image_width=84",
                                             "robot.camera.image_height=64"});
  } else {
    argv.push_back("_config:=" + source("configs/pipelines/minimal.yaml"));
  }
  const fs::path log = fs::temp_directory_path() / "saferpath_ros_latency_bench" / (name + ".log");
  saferpath::test::ChildProcess node(argv, log.string());

  ros::NodeHandle nh;
  std::mutex mutex;
  std::condition_variable arrived;
  std::map<std::uint64_t, std::pair<double, Clock::time_point>> reports;  // frame -> (ms, when received)
  auto sub = nh.subscribe<std_msgs::Float64MultiArray>(
      "/" + name + "/latency", 100, [&](const std_msgs::Float64MultiArray::ConstPtr& m) {
        const std::lock_guard<std::mutex> lock(mutex);
        reports[static_cast<std::uint64_t>(m->data[0])] = {m->data[1], Clock::now()};
        arrived.notify_all();
      });
  ros::Publisher image_pub = nh.advertise<sensor_msgs::Image>(prefix + "/image", 1);
  ros::Publisher odom_pub = nh.advertise<nav_msgs::Odometry>(prefix + "/odom", 10);
  std::atomic<bool> stop{false};
  std::thread odometry([&] {
    while (!stop) {
      nav_msgs::Odometry o;
      o.header.stamp = ros::Time::now();
      o.header.frame_id = "odom";
      o.pose.pose.orientation.w = 1.0;
      odom_pub.publish(o);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  cv::Mat bgr = cv::imread(fixtures + "/images/frame_0.png", cv::IMREAD_COLOR), rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  if (!nomad) cv::resize(rgb, rgb, cv::Size(640, 480));
  sensor_msgs::Image image = saferpath::ros1::image_from_mat(rgb, "rgb8", "camera", 0.0);

  std::uint64_t expected = 0;  // the node numbers its planned frames 0, 1, ...
  // Sends one image and waits for its report; false after 10 s without one.
  const auto one = [&](double& node_ms, double& round_ms) {
    const auto sent = Clock::now();
    image.header.stamp = ros::Time::now();
    image_pub.publish(image);
    std::unique_lock<std::mutex> lock(mutex);
    if (!arrived.wait_for(lock, std::chrono::seconds(10), [&] { return reports.count(expected) > 0; })) return false;
    node_ms = reports[expected].first;
    round_ms = std::chrono::duration<double, std::milli>(reports[expected].second - sent).count();
    ++expected;
    return true;
  };
  // Warm up: wait for the connections, then NoMaD's context queue (its first three frames
  // stop; they are reported too: every planned frame's decision reaches a command).
  bool connected = false;
  for (int i = 0; i < 200 && !connected; ++i) {
    connected = image_pub.getNumSubscribers() > 0 && odom_pub.getNumSubscribers() > 0 && sub.getNumPublishers() > 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // odometry flowing
  double node_ms = 0.0, round_ms = 0.0;
  bool ok = connected;
  for (int i = 0; i < 6 && ok; ++i) ok = one(node_ms, round_ms);
  if (!ok) {
    stop = true;
    odometry.join();
    state.SkipWithError(("no latency report from the node (see " + log.string() + ")").c_str());
    return;
  }
  std::vector<double> node_times, round_times;
  // Images arrive at any phase of the control loop: a seeded random pause before each.
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> pause(0.0, 0.15);
  for (auto _ : state) {
    state.PauseTiming();
    std::this_thread::sleep_for(std::chrono::duration<double>(pause(random)));
    state.ResumeTiming();
    if (!one(node_ms, round_ms)) {
      state.SkipWithError("a frame got no command within 10 s");
      break;
    }
    state.SetIterationTime(node_ms / 1e3);
    node_times.push_back(node_ms);
    round_times.push_back(round_ms);
  }
  stop = true;
  odometry.join();
  node.signal(SIGINT);
  node.wait_for(10.0);
  state.counters["p50_ms"] = quantile(node_times, 0.5);
  state.counters["p95_ms"] = quantile(node_times, 0.95);
  state.counters["sent_to_report_ms"] = quantile(round_times, 0.5);
  state.SetLabel(std::string(nomad ? "nomad fixture" : "minimal") + " pipeline, control " + std::to_string(rate) + " Hz");
}
BENCHMARK(BM_ImageToFirstCommand)
    ->Args({0, 10})
    ->Args({0, 100})
    ->Args({1, 10})
    ->Args({1, 100})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
