// `saferpath replay --bag` and `saferpath topomap from-bag` on bags written here with the rosbag
// C++ API: bag replay decides as folder replay of the same frames; the topomap keeps one frame
// per period.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <rosbag/bag.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>

#include "../support/cli_run.h"
#include "saferpath/ros/message_conversion.h"

namespace saferpath {
namespace {

namespace fs = std::filesystem;

using Result = test::CliResult;
Result run(const std::string& arguments) { return test::run_cli(arguments); }

std::string source(const std::string& relative) { return std::string(SAFERPATH_SOURCE_DIR) + "/" + relative; }

fs::path work(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "saferpath_bag_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

nav_msgs::Odometry odometry(double t, double x, double y, double yaw, double v) {
  nav_msgs::Odometry o;
  o.header.stamp = ros::Time(t);
  o.header.frame_id = "odom";
  o.pose.pose.position.x = x;
  o.pose.pose.position.y = y;
  o.pose.pose.orientation.z = std::sin(0.5 * yaw);
  o.pose.pose.orientation.w = std::cos(0.5 * yaw);
  o.twist.twist.linear.x = v;
  return o;
}

// The columns of frames.csv that say what was decided (not the image name nor the timings).
std::vector<std::string> decisions(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<std::string> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::stringstream s(line);
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    std::string kept;
    for (std::size_t c = 0; c < cells.size(); ++c)
      if (c != 1 && (c < 14 || c > 17)) kept += cells[c] + ",";  // 1: image; 14-17: stage milliseconds
    rows.push_back(kept);
  }
  return rows;
}

TEST(BagReplay, ABagIsReplayedAsTheFolderOfTheSameFramesWithTheirOdometry) {
  const fs::path dir = work("replay");
  const std::string fixtures = source("tests/fixtures/models");
  fs::create_directories(dir / "frames");
  std::ofstream odom_csv(dir / "odom.csv");
  odom_csv << "time,x,y,yaw,v,omega\n";
  rosbag::Bag raw((dir / "raw.bag").string(), rosbag::bagmode::Write);
  rosbag::Bag packed((dir / "packed.bag").string(), rosbag::bagmode::Write);
  for (int k = 0; k < 6; ++k) {
    const std::string name = "frame_" + std::to_string(k) + ".png";
    fs::copy_file(fixtures + "/images/" + name, dir / "frames" / name);
    const double t = 10.0 + 0.5 * k, x = 0.08 * k, y = 0.01 * k * k, yaw = 0.05 * k, v = 0.16;
    odom_csv << t << "," << x << "," << y << "," << yaw << "," << v << ",0\n";
    cv::Mat bgr = cv::imread(fixtures + "/images/" + name, cv::IMREAD_COLOR), rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    sensor_msgs::Image image = ros1::image_from_mat(rgb, "rgb8", "camera", t);
    sensor_msgs::CompressedImage png;
    png.header = image.header;
    png.format = "png";
    cv::imencode(".png", bgr, png.data);
    // Odometry at 4x the frame rate, linear between the frames: interpolation gives the rows.
    for (int q = 0; q < 4 && (k < 5 || q == 0); ++q) {
      const double s = t + 0.125 * q, kk = k + 0.25 * q;
      const nav_msgs::Odometry o = odometry(s, 0.08 * kk, 0.01 * (k * k + (2 * k + 1) * 0.25 * q), 0.05 * kk, v);
      raw.write("/odom", ros::Time(s), o);
      packed.write("/odom", ros::Time(s), o);
    }
    raw.write("/camera/image_raw", ros::Time(t + 0.01), image);  // received a little after capture
    packed.write("/camera/image_raw/compressed", ros::Time(t + 0.01), png);
  }
  raw.close();
  packed.close();
  odom_csv.close();
  const std::string pipeline = "replay " + source("configs/pipelines/nomad.yaml") +
                               " --set pipeline.guidance.model_dir=" + fixtures + "/nomad" +
                               " --set pipeline.guidance.mode=explore --set pipeline.mapper.depth.model=" + fixtures +
                               "/depth_anything_v2/model.onnx --set pipeline.mapper.depth.input_size=56"
                               " --set robot.camera.image_width=84 --set robot.camera.image_height=64";
  const Result folder = run(pipeline + " --images " + (dir / "frames").string() + " --odom " +
                            (dir / "odom.csv").string() + " --out " + (dir / "folder_out").string());
  ASSERT_EQ(folder.code, 0) << folder.output;
  const Result bag = run(pipeline + " --bag " + (dir / "raw.bag").string() +
                         " --image-topic /camera/image_raw --odom-topic /odom --out " + (dir / "bag_out").string());
  ASSERT_EQ(bag.code, 0) << bag.output;
  EXPECT_NE(bag.output.find("6 frames from " + (dir / "raw.bag").string() + " topic /camera/image_raw"),
            std::string::npos) << bag.output;
  EXPECT_NE(bag.output.find("frame 3 /camera/image_raw#3 t=11.50s"), std::string::npos) << bag.output;
  const Result compressed = run(pipeline + " --bag " + (dir / "packed.bag").string() +
                                " --image-topic /camera/image_raw/compressed --odom-topic /odom --out " +
                                (dir / "packed_out").string());
  ASSERT_EQ(compressed.code, 0) << compressed.output;
  const std::vector<std::string> expected = decisions(dir / "folder_out" / "frames.csv");
  ASSERT_EQ(expected.size(), 6u);
  // Frames 3-5 have guidance (8 samples) and a decision on it: the comparison is not of stops alone.
  EXPECT_NE(expected[3].find(",ok,8,"), std::string::npos) << expected[3];
  EXPECT_NE(expected[5].find("rotate"), std::string::npos) << expected[5];
  EXPECT_EQ(decisions(dir / "bag_out" / "frames.csv"), expected);
  EXPECT_EQ(decisions(dir / "packed_out" / "frames.csv"), expected);
  EXPECT_TRUE(fs::exists(dir / "bag_out" / "frame_00005.png"));
}

TEST(BagReplay, BagErrorsNameTheBagAndItsTopics) {
  const fs::path dir = work("errors");
  const std::string minimal = "replay " + source("configs/pipelines/minimal.yaml");
  Result r = run(minimal + " --bag " + (dir / "missing.bag").string() + " --image-topic /camera");
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("cannot open the bag " + (dir / "missing.bag").string()), std::string::npos) << r.output;
  {
    rosbag::Bag bag((dir / "odom_only.bag").string(), rosbag::bagmode::Write);
    bag.write("/odom", ros::Time(1.0), odometry(1.0, 0, 0, 0, 0));
  }
  r = run(minimal + " --bag " + (dir / "odom_only.bag").string() + " --image-topic /camera");
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("no camera messages on /camera; its topics:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/odom (nav_msgs/Odometry)"), std::string::npos) << r.output;
  r = run(minimal + " --bag " + (dir / "odom_only.bag").string() + " --image-topic /odom");
  EXPECT_NE(r.output.find("carries nav_msgs/Odometry on /odom, not sensor_msgs/Image"), std::string::npos) << r.output;
  r = run(minimal + " --bag x.bag");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("--image-topic"), std::string::npos) << r.output;
  r = run(minimal + " --bag x.bag --images y --image-topic /c");
  EXPECT_EQ(r.code, 1) << r.output;
}

// Frame k is a solid grey of level 8 * k, so a node says which frame it is.
cv::Mat frame_of(int k) { return cv::Mat(12, 16, CV_8UC3, cv::Scalar::all(8 * k)); }

int frame_index(const fs::path& png) {
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  return image.empty() ? -1 : image.at<cv::Vec3b>(0, 0)[0] / 8;
}

TEST(TopomapFromBag, OneFramePerPeriodFromTheFirstAsCreateTopomapDoes) {
  const fs::path dir = work("topomap");
  {
    rosbag::Bag bag((dir / "drive.bag").string(), rosbag::bagmode::Write);
    for (int k = 0; k <= 30; ++k) {
      if (k >= 12 && k <= 23) continue;  // the camera dropped out for 1.2 s
      const double t = 100.0 + 0.1 * k + (k % 3 == 1 ? 0.004 : -0.003 * (k % 3));  // jitter
      bag.write("/usb_cam/image_raw", ros::Time(t), ros1::image_from_mat(frame_of(k), "rgb8", "camera", t));
      bag.write("/odom", ros::Time(t), odometry(t, 0.05 * k, 0.0, 0.0, 0.2));
    }
  }
  const fs::path out = dir / "map";
  const Result r = run("topomap from-bag " + (dir / "drive.bag").string() + " --image-topic /usb_cam/image_raw --dt 1.0"
                       " --odom-topic /odom --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("4 nodes from 19 frames"), std::string::npos) << r.output;
  // Node i is the first frame at or after 100 + i s: frames 0 and 10; frame 24 (the first after
  // the gap, past 102 s); then 30 (103 s).
  std::vector<int> nodes;
  for (int i = 0; fs::exists(out / (std::to_string(i) + ".png")); ++i) nodes.push_back(frame_index(out / (std::to_string(i) + ".png")));
  EXPECT_EQ(nodes, (std::vector<int>{0, 10, 24, 30}));
  std::ifstream odom(out / "odom.csv");
  std::string header, row;
  std::getline(odom, header);
  EXPECT_EQ(header, "node,time,x,y,theta");
  for (int i = 0; i < 3; ++i) std::getline(odom, row);
  EXPECT_EQ(row.rfind("2,102.4", 0), 0u) << row;
  EXPECT_NE(row.find(",1.2,0,0"), std::string::npos) << row;  // x = 0.05 * 24

  // An existing, non-empty folder is refused; a missing topic names the bag's topics.
  const Result again = run("topomap from-bag " + (dir / "drive.bag").string() + " --image-topic /usb_cam/image_raw --out " +
                           out.string());
  EXPECT_EQ(again.code, 1) << again.output;
  EXPECT_NE(again.output.find("exists and is not an empty folder"), std::string::npos) << again.output;
  const Result wrong = run("topomap from-bag " + (dir / "drive.bag").string() + " --image-topic /camera --out " +
                           (dir / "other").string());
  EXPECT_EQ(wrong.code, 4) << wrong.output;
  EXPECT_NE(wrong.output.find("/usb_cam/image_raw (sensor_msgs/Image)"), std::string::npos) << wrong.output;
  EXPECT_FALSE(fs::exists(dir / "other"));
}

}  // namespace
}  // namespace saferpath
