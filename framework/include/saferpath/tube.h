#pragma once
// The safety tube around a trajectory: points across the robot's width at every pose and
// between poses, where a refiner's constraint S(point) <= delta must hold.

#include <cstddef>
#include <vector>

#include "saferpath/geometry.h"
#include "saferpath/score_field.h"
#include "saferpath/trajectory.h"

namespace saferpath {

// Where the tube of a trajectory is sampled.
//
// Stations: every pose with index >= first_pose, and `interpolation` evenly spaced stations
// strictly inside every segment (k, k+1) with k + 1 >= first_pose. At each station,
// `lateral_points` points spread evenly across the width along the normal n = (-sin θ, cos θ)
// (θ = the pose's heading at a pose station, the segment's direction inside a segment):
// 1 = centre only, 2 = both edges, 3 = edges and centre, ... Poses before `first_pose` (the
// robot itself: pose 0) are not checked — the camera cannot see the ground under the robot.
struct TubeSpec {
  double width = 0.3;          // metres, the tube width d (usually the robot width)
  int lateral_points = 3;      // >= 1
  int interpolation = 3;       // >= 0
  std::size_t first_pose = 1;  // >= 0
};

// Number of points append_tube_points() adds for `pose_count` poses.
std::size_t tube_point_count(std::size_t pose_count, const TubeSpec& spec);

// Appends the tube points of `poses` (station by station, in the poses' frame) to `out`.
// `station_of`, if given, receives for each point the index of the pose the station belongs
// to (a segment's stations belong to its end pose).
void append_tube_points(const std::vector<Pose2>& poses, const TubeSpec& spec, std::vector<Point2>& out,
                        std::vector<std::size_t>* station_of = nullptr);

// Result of an independent tube check.
struct TubeCheck {
  bool safe = false;          // every point scores <= threshold (and there was something to check)
  double max_score = 0.0;     // largest score found
  std::size_t points = 0;     // points checked
  std::size_t violations = 0; // points scoring above the threshold
};

// Checks a trajectory against a field on a dense tube, independent of any solver's own
// constraint points: stations every `spacing` metres of arc length from pose `first_pose` to
// the end, `lateral_points` across `width`. Used to verify a refiner's "feasible" claims.
TubeCheck check_tube(const Trajectory& trajectory, const ScoreField& field, double width, double threshold,
                     double spacing = 0.02, int lateral_points = 5, std::size_t first_pose = 1);

// What a "feasible" claim is checked against: every point of the dense tube of `width` from
// pose `first_pose` scores <= `threshold` (δ).
struct FeasibilityCheck {
  double threshold = 0.0;      // δ, score units
  double width = 0.3;          // metres, the tube width (the refiner's, usually the robot's width)
  std::size_t first_pose = 1;  // first pose whose tube is checked
};

// The one independent check of a feasible claim, used by every refiner before it reports
// `feasible` and by the emergency indicator for claims no refiner verified: check_tube() at its
// default spacing (2 cm) and lateral points (5).
TubeCheck verify_feasibility(const Trajectory& trajectory, const ScoreField& field, const FeasibilityCheck& check);

// The candidate whose check_tube() (with `width`, at the default spacing and lateral points
// from pose 1) has the lowest maximum score on `field`; ties go to the one with fewer points
// scoring above `threshold`, then to the lower index. Candidates that are empty or not finite
// are never chosen. Returns -1 when no candidate can be chosen.
int safest_trajectory(const std::vector<Trajectory>& candidates, const ScoreField& field, double width,
                      double threshold = kObstacleBoundary);

// Every candidate that safest_trajectory() may choose, safest first, in its order (lowest
// maximum score, then fewer points above `threshold`, then lower index); empty and non-finite
// candidates are left out. safest_trajectory() is the first entry (or -1 when this is empty).
std::vector<int> rank_by_safety(const std::vector<Trajectory>& candidates, const ScoreField& field, double width,
                                double threshold = kObstacleBoundary);

}  // namespace saferpath
