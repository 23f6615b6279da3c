#pragma once
// How close a trial came to its goal: the measure behind the summaries' near-miss table.

#include <vector>

#include "saferpath/geometry.h"

namespace saferpath::experiment {

// The distance from `goal` to the polyline through `path` (the segments between consecutive
// positions; one position alone is a point). A trial record's path holds one position per camera
// frame plus the final one, so this is the closest approach of the straight-line interpolation
// between frames. An empty path gives +infinity.
double closest_approach(const std::vector<Point2>& path, const Point2& goal);

}  // namespace saferpath::experiment
