#include "saferpath/sim/reachability.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace saferpath::sim {

bool reachable(const World& world, const Bounds2& area, double radius, double resolution, Point2 start,
               const std::function<bool(Point2)>& is_target) {
  if (area.empty() || !(area.max.x > area.min.x) || !(area.max.y > area.min.y))
    throw std::invalid_argument("reachable: the area is empty");
  if (!(resolution > 0.0) || !(radius > 0.0))
    throw std::invalid_argument("reachable: resolution and radius must be > 0");
  const double cols_exact = std::ceil((area.max.x - area.min.x) / resolution);
  const double rows_exact = std::ceil((area.max.y - area.min.y) / resolution);
  if (!(cols_exact * rows_exact <= kMaxReachabilityCells)) {
    std::ostringstream m;
    m << std::setprecision(4) << "the solvability check's " << resolution << " m grid over the world ("
      << area.max.x - area.min.x << " m x " << area.max.y - area.min.y << " m) would have " << cols_exact * rows_exact
      << " cells, more than " << kMaxReachabilityCells
      << ": keep the scene's obstacles, randomiser regions and mission within about 140 m x 140 m";
    throw std::runtime_error(m.str());
  }
  const int cols = static_cast<int>(cols_exact);
  const int rows = static_cast<int>(rows_exact);
  const auto centre = [&](int r, int c) { return Point2{area.min.x + (c + 0.5) * resolution, area.min.y + (r + 0.5) * resolution}; };
  cv::Mat free(rows, cols, CV_8UC1);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) free.at<unsigned char>(r, c) = world.clearance(centre(r, c)) > radius ? 255 : 0;
  const int sc = static_cast<int>(std::floor((start.x - area.min.x) / resolution));
  const int sr = static_cast<int>(std::floor((start.y - area.min.y) / resolution));
  if (sc < 0 || sr < 0 || sc >= cols || sr >= rows || !free.at<unsigned char>(sr, sc)) return false;
  cv::Mat labels;
  cv::connectedComponents(free, labels, 4, CV_32S);
  const int component = labels.at<int>(sr, sc);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      if (labels.at<int>(r, c) == component && is_target(centre(r, c))) return true;
  return false;
}

}  // namespace saferpath::sim
