#pragma once
// Navigation-model outputs to metric robot-frame trajectories (docs/algorithms.md, "Learned
// guidance": output conventions, metric scale).
//
// The models predict in the robot frame at capture with ROS axes (x forward, y left), as
// upstream trains them (vint_dataset: positions rotated into the current pose's frame), in
// normalised units: one unit = one training waypoint step. A trajectory here is the origin
// followed by the predicted waypoints, positions multiplied by `scale` metres per unit, one
// waypoint every `dt` seconds.

#include <array>
#include <cstddef>
#include <vector>

#include "saferpath/geometry.h"
#include "saferpath/trajectory.h"

namespace saferpath::models {

// Where the waypoints' headings come from.
enum class HeadingSource {
  kGeometry,  // the direction of travel (set_headings_from_geometry), as the official controller
  kModel,     // GNM / ViNT: atan2 of the model's L2-normalised (cos, sin) columns
};

// GNM / ViNT: `action` holds `steps` rows (dx, dy, c, s) as the network outputs them (raw:
// before the cumulative sum and the normalisation that upstream's head applies). Positions are
// the cumulative sums of (dx, dy); with kModel the heading of waypoint k is the angle of
// (c, s)/|(c, s)| (0 when both are 0), that of the origin 0.
// Returns steps + 1 poses in model units (scale 1), frame kRobot.
std::vector<Pose2> decode_gnm_vint(const float* action, std::size_t steps, HeadingSource heading);

// The range ACTION_STATS gives for the per-step deltas (dx, dy): normalised n in [-1, 1]
// maps to (n + 1) / 2 * (max - min) + min.
struct ActionStats {
  std::array<double, 2> min{-2.5, -4.0};
  std::array<double, 2> max{5.0, 4.0};
};

// NoMaD: `naction` holds `steps` normalised per-step deltas (nx, ny) (a DDPM sample).
// Unnormalised with `stats`, summed cumulatively (upstream get_action). Returns steps + 1
// poses in model units, headings from geometry.
std::vector<Pose2> decode_nomad(const float* naction, std::size_t steps, const ActionStats& stats);

// Model-unit poses to a metric robot-frame trajectory: positions times `scale` (metres per
// unit), headings kept, one pose every `dt` seconds, frame kRobot.
Trajectory to_metric(const std::vector<Pose2>& model_units, double scale, double dt);

}  // namespace saferpath::models
