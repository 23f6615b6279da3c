#pragma once
// A topological map: the goal images 0.png ... N.png recorded along a route.

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "saferpath/geometry.h"

namespace saferpath::models {

// The images of a topomap folder, in node order.
//
// The folder holds one image per node named by its index: 0.png, 1.png, ... (also .jpg/.jpeg).
// Nodes are sorted by the integer value of the name, as upstream does. Files of other types
// are ignored. Throws std::runtime_error naming the folder (and the file) when the folder does
// not exist or is not a folder, holds no node images, an image name is not a whole number, two
// images have the same number, the numbers are not 0 ... N without gaps, or an image cannot be
// read.
//
// An `odom.csv` beside the images (written by `saferpath topomap record`: header
// `node,time,x,y,theta`, one row per node in node order) gives the pose each node was recorded
// at; a folder without one has no poses. Throws std::runtime_error naming the file and line when
// the file is there but its header, a row's node number or a value is wrong, or its rows do not
// cover the nodes 0 ... N exactly.
class TopologicalMap {
 public:
  explicit TopologicalMap(const std::string& folder);

  const std::string& folder() const { return folder_; }
  std::size_t size() const { return nodes_.size(); }
  // Node `index` as CV_8UC3 in RGB order.
  const cv::Mat& node(std::size_t index) const { return nodes_.at(index); }
  // The recorded node poses (odom.csv), one per node; empty when the folder has no odom.csv.
  const std::vector<Pose2>& poses() const { return poses_; }

 private:
  std::string folder_;
  std::vector<cv::Mat> nodes_;
  std::vector<Pose2> poses_;
};

}  // namespace saferpath::models
