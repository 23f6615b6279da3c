// saferpath topomap from-bag FILE.bag --image-topic T --dt S --out DIR [--odom-topic O]: a
// topological map from a recorded drive, as visualnav-transformer's create_topomap.py builds
// one (an image every S seconds), with odom.csv when the bag has odometry (docs/ros.md).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "commands.h"
#include "exit_codes.h"
#include "saferpath/ros/bag_reading.h"

namespace saferpath::cli {
namespace fs = std::filesystem;

int topomap_from_bag(const Arguments& args) {
  if (args.positional.size() != 1) throw UsageError("topomap from-bag takes one BAG file");
  if (!args.has("--image-topic")) throw UsageError("topomap from-bag needs --image-topic TOPIC (the camera)");
  if (!args.has("--out")) throw UsageError("topomap from-bag needs --out DIR (the topomap folder to write)");
  const double dt = args.number("--dt", 1.0, 1e-3, 3600.0);
  const fs::path target(args.value("--out"));
  std::error_code ec;
  if (fs::exists(target, ec) && !(fs::is_directory(target, ec) && fs::is_empty(target, ec)))
    throw UsageError("--out " + target.string() + " exists and is not an empty folder; remove it or name another");
  const std::string bag = args.positional[0], topic = args.value("--image-topic");
  const std::string odom_topic = args.value("--odom-topic");
  std::vector<RobotState> odometry;
  if (!odom_topic.empty()) odometry = ros1::read_bag_odometry(bag, odom_topic);

  const fs::path staging = target.string() + ".partial-" + std::to_string(::getpid());
  fs::remove_all(staging, ec);
  fs::create_directories(staging);
  std::ostringstream odom;
  odom << std::setprecision(12) << "node,time,x,y,theta\n";
  ros1::BagImageReader reader(bag, topic);
  ros1::BagImage image;
  std::size_t nodes = 0, frames = 0, unreadable = 0;
  double first = 0.0;
  long next_slot = 0;  // node i is the first readable frame stamped at or after first + i * dt
  while (reader.next(image)) {
    ++frames;
    if (!image.error.empty()) {
      ++unreadable;
      std::cerr << "saferpath: warning: " << image.error << "; skipped\n";
      continue;
    }
    if (nodes == 0) first = image.time;
    const double offset = image.time - first;
    if (nodes > 0 && offset + 1e-9 < next_slot * dt) continue;
    RobotState state;
    if (!odometry.empty() && !ros1::odometry_at(odometry, image.time, 0.5, state)) {
      std::cerr << "saferpath: warning: frame " << image.index << " at " << image.time << " s has no odometry on "
                << odom_topic << " around it; skipped\n";
      continue;
    }
    cv::Mat bgr;
    cv::cvtColor(image.rgb, bgr, cv::COLOR_RGB2BGR);
    const fs::path file = staging / (std::to_string(nodes) + ".png");
    if (!cv::imwrite(file.string(), bgr)) throw std::runtime_error("cannot write " + file.string());
    if (!odometry.empty())
      odom << nodes << ',' << image.time << ',' << state.pose.x << ',' << state.pose.y << ',' << state.pose.theta << '\n';
    ++nodes;
    next_slot = static_cast<long>(std::floor(offset / dt + 1e-9)) + 1;
  }
  if (nodes == 0) {
    fs::remove_all(staging, ec);
    throw std::runtime_error("the bag " + bag + " has no readable camera frame on " + topic);
  }
  if (!odometry.empty()) {
    std::ofstream out(staging / "odom.csv");
    out << odom.str();
    if (!out) throw std::runtime_error("cannot write " + (staging / "odom.csv").string());
  }
  fs::remove(target, ec);  // an empty folder
  if (!target.parent_path().empty()) fs::create_directories(target.parent_path());
  fs::rename(staging, target);
  std::cout << "topomap: " << target.string() << " (" << nodes << " nodes from " << frames << " frames on " << topic
            << ", one every " << dt << " s" << (odometry.empty() ? "" : ", odom.csv from " + odom_topic)
            << (unreadable > 0 ? ", " + std::to_string(unreadable) + " unreadable frame(s) skipped" : "") << ")\n";
  return kExitOk;
}

}  // namespace saferpath::cli
