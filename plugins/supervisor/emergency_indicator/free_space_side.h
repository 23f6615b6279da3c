#pragma once
// Which side of the robot has more free space, measured on a score field.

#include <cstddef>

#include "saferpath/score_field.h"

namespace saferpath::supervisor {

// A near-field box in the robot frame, sampled on a square grid.
struct NearField {
  double x_min = 0.3;      // metres ahead, start
  double x_max = 1.5;      // metres ahead, end
  double half_width = 1.0; // metres to each side
  double resolution = 0.05;
  double free_below = 0.0; // a point is free when its score is below this
};

struct FreeSpaceCount {
  std::size_t left = 0;   // free, observed points with y > 0
  std::size_t right = 0;  // free, observed points with y < 0
  std::size_t sampled = 0;
};

// Counts the free, observed grid points of `region` on each side (points on y = 0 count for
// neither).
FreeSpaceCount count_free_space(const ScoreField& field, const NearField& region);

}  // namespace saferpath::supervisor
