#pragma once
// A topological map: the goal images 0.png ... N.png recorded along a route.

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace saferpath::models {

// The images of a topomap folder, in node order.
//
// The folder holds one image per node named by its index: 0.png, 1.png, ... (also .jpg/.jpeg).
// Nodes are sorted by the integer value of the name, as upstream does. Files of other types
// are ignored. Throws std::runtime_error naming the folder (and the file) when the folder does
// not exist or is not a folder, holds no node images, an image name is not a whole number, two
// images have the same number, the numbers are not 0 ... N without gaps, or an image cannot be
// read.
class TopologicalMap {
 public:
  explicit TopologicalMap(const std::string& folder);

  const std::string& folder() const { return folder_; }
  std::size_t size() const { return nodes_.size(); }
  // Node `index` as CV_8UC3 in RGB order.
  const cv::Mat& node(std::size_t index) const { return nodes_.at(index); }

 private:
  std::string folder_;
  std::vector<cv::Mat> nodes_;
};

}  // namespace saferpath::models
