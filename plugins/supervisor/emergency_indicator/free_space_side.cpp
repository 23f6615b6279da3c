#include "free_space_side.h"

#include <cmath>
#include <vector>

namespace saferpath::supervisor {

FreeSpaceCount count_free_space(const ScoreField& field, const NearField& r) {
  std::vector<Point2> points;
  const int nx = static_cast<int>(std::floor((r.x_max - r.x_min) / r.resolution + 1e-9)) + 1;
  const int ny = static_cast<int>(std::floor(r.half_width / r.resolution + 1e-9));
  for (int i = 0; i < nx; ++i)
    for (int j = -ny; j <= ny; ++j) {
      if (j == 0) continue;
      points.push_back({r.x_min + i * r.resolution, j * r.resolution});
    }
  std::vector<double> scores(points.size());
  std::vector<unsigned char> observed(points.size());
  field.score(points.data(), points.size(), scores.data());
  field.observed(points.data(), points.size(), observed.data());
  FreeSpaceCount count;
  count.sampled = points.size();
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!(scores[k] < r.free_below) || observed[k] == 0) continue;
    (points[k].y > 0 ? count.left : count.right) += 1;
  }
  return count;
}

}  // namespace saferpath::supervisor
