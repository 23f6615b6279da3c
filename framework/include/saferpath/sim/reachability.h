#pragma once
// Whether a trial can be solved at all: is there a collision-free way for the robot from the
// start to the success region, through the whole world (prior and unseen obstacles)?

#include <functional>

#include "saferpath/geometry.h"
#include "saferpath/sim/world.h"

namespace saferpath::sim {

// The free space for a disc of `radius` (cells whose centre has world clearance > radius),
// rasterised over `area` at `resolution` metres, and its 4-connected component containing
// `start`. True when some cell of that component satisfies `is_target` (called with the cell
// centre). False when the start cell itself is not free. Resolution-limited: a gap narrower
// than the disc by less than about one cell may be judged either way.
// Throws std::invalid_argument for an empty area or a non-positive resolution or radius, and
// std::runtime_error (with the area and the cell count) when the grid would have more than
// kMaxReachabilityCells cells (5e7: 140 m x 140 m at 2 cm; the labels alone take 4 bytes each).
inline constexpr double kMaxReachabilityCells = 5e7;
bool reachable(const World& world, const Bounds2& area, double radius, double resolution, Point2 start,
               const std::function<bool(Point2)>& is_target);

}  // namespace saferpath::sim
