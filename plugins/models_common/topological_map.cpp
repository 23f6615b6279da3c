#include "topological_map.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace saferpath::models {
namespace fs = std::filesystem;

namespace {

bool is_image(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

bool is_whole_number(const std::string& s) {
  return !s.empty() && s.size() <= 9 &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

// The poses of odom.csv (node,time,x,y,theta), checked against the node count.
std::vector<Pose2> read_node_poses(const fs::path& file, std::size_t node_count) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("topomap " + file.string() + ": cannot open the file");
  const auto fail = [&](std::size_t line, const std::string& what) {
    throw std::runtime_error("topomap " + file.string() + ":" + std::to_string(line) + ": " + what);
  };
  std::string text;
  std::getline(in, text);
  if (!text.empty() && text.back() == '\r') text.pop_back();
  if (text != "node,time,x,y,theta") fail(1, "the header must be 'node,time,x,y,theta', found '" + text + "'");
  std::vector<Pose2> poses;
  std::size_t line = 1;
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.empty()) continue;
    std::istringstream row(text);
    std::string cell;
    std::vector<std::string> cells;
    std::vector<double> values;
    while (std::getline(row, cell, ',')) {
      cells.push_back(cell);
      std::istringstream number(cell);
      double v = 0.0;
      if (!(number >> v) || !(number >> std::ws).eof() || !std::isfinite(v))
        fail(line, "'" + cell + "' is not a finite number");
      values.push_back(v);
    }
    if (values.size() != 5) fail(line, "expected 5 values (node,time,x,y,theta), found " + std::to_string(values.size()));
    if (values[0] != static_cast<double>(poses.size()))
      fail(line, "node '" + cells[0] + "' out of order: expected node " + std::to_string(poses.size()));
    poses.push_back({values[2], values[3], values[4]});
  }
  if (poses.size() != node_count)
    fail(line, "has poses of " + std::to_string(poses.size()) + " nodes, the folder has " + std::to_string(node_count) +
                   " node images");
  return poses;
}

}  // namespace

TopologicalMap::TopologicalMap(const std::string& folder) : folder_(folder) {
  std::error_code ec;
  if (!fs::exists(folder_, ec)) throw std::runtime_error("topomap folder not found: " + folder_);
  if (!fs::is_directory(folder_, ec)) throw std::runtime_error("topomap " + folder_ + " is not a folder");
  std::map<long, fs::path> by_index;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder_, ec)) {
    if (!entry.is_regular_file() || !is_image(entry.path())) continue;
    const std::string stem = entry.path().stem().string();
    if (!is_whole_number(stem))
      throw std::runtime_error("topomap " + folder_ + ": image '" + entry.path().filename().string() +
                               "' is not named by its node number (0.png, 1.png, ...)");
    const long index = std::stol(stem);
    const auto [it, inserted] = by_index.emplace(index, entry.path());
    if (!inserted)
      throw std::runtime_error("topomap " + folder_ + ": node " + std::to_string(index) + " has two images ('" +
                               it->second.filename().string() + "' and '" + entry.path().filename().string() + "')");
  }
  if (ec) throw std::runtime_error("topomap " + folder_ + ": cannot list the folder: " + ec.message());
  if (by_index.empty()) throw std::runtime_error("topomap " + folder_ + " is empty: no node images 0.png ... N.png");
  long expected = 0;
  for (const auto& [index, path] : by_index) {
    if (index != expected)
      throw std::runtime_error("topomap " + folder_ + ": node numbers must be 0 ... N without gaps; node " +
                               std::to_string(expected) + " is missing (next image is '" + path.filename().string() +
                               "')");
    ++expected;
    const cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_COLOR);
    if (bgr.empty()) throw std::runtime_error("topomap " + folder_ + ": cannot read image '" + path.string() + "'");
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    nodes_.push_back(std::move(rgb));
  }
  const fs::path odom = fs::path(folder_) / "odom.csv";
  if (fs::exists(odom, ec)) poses_ = read_node_poses(odom, nodes_.size());
}

}  // namespace saferpath::models
