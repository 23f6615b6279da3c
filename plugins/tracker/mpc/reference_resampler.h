#pragma once
// The MPC reference: the decision trajectory resampled at equal arc-length steps, starting at
// the point of the trajectory nearest the robot.

#include <vector>

#include "saferpath/geometry.h"

namespace saferpath::mpc {

// The result of resample_from_nearest().
struct ResampledReference {
  std::vector<Pose2> poses;   // `count` poses, same frame as the input path
  double start_arc = 0.0;     // arc length (m) of the nearest point along the input path
  int padded = 0;             // how many trailing poses hold the last pose (path too short)
};

// Resamples `path` (>= 1 finite pose; any frame) at arc-length steps of `spacing` metres (>= 0),
// starting at the point of the polyline nearest to `origin` (the earliest one on ties), and
// returns `count` (>= 1) poses. Positions are interpolated linearly along the segments;
// headings are interpolated along the shortest turn between the segment's end poses and
// wrapped. Past the end of the path the last pose is held.
ResampledReference resample_from_nearest(const std::vector<Pose2>& path, Point2 origin, double spacing, int count);

}  // namespace saferpath::mpc
