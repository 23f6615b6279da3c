#pragma once
// Random obstacle placement for worlds, deterministic per trial seed.

#include <cstdint>
#include <string>
#include <vector>

#include "saferpath/sim/obstacle.h"

namespace saferpath::sim {

// A disc that randomised obstacles must keep clear of (e.g. around the start and the goal).
struct KeepClear {
  Point2 centre;        // metres, world frame
  double radius = 0.0;  // metres, >= 0: every placed outline stays at least this far from centre
};

// How to draw `count` obstacles of one kind. Ranges are [lo, hi] with lo <= hi; a range with
// lo == hi is a constant.
struct RandomiserSpec {
  Obstacle::Shape shape = Obstacle::Shape::kBox;
  int count = 0;
  Bounds2 region;                                                  // every placed outline lies inside it entirely
  double size_x_lo = 0.3, size_x_hi = 0.3;                         // box full size along its x, metres
  double size_y_lo = 0.3, size_y_hi = 0.3;                         // box full size along its y, metres
  double radius_lo = 0.15, radius_hi = 0.15;                       // cylinder radius, metres
  double yaw_lo = -3.141592653589793, yaw_hi = 3.141592653589793;  // box yaw, radians
  double height_lo = 0.5, height_hi = 0.5;                         // metres
  double min_spacing = 0.0;  // metres: outline gap to every obstacle in `avoid`, >= 0
  std::vector<KeepClear> keep_clear;
  Colour colour{200, 80, 60};
  Layer layer = Layer::kUnseen;
  int max_attempts = 2000;  // draws per obstacle before giving up, >= 1
};

// Draws spec.count obstacles from a generator seeded with `seed` (derive one with
// derive_seed). Each obstacle is drawn until it lies inside the region, clear of every
// keep-clear disc, and at least min_spacing from every obstacle of `avoid` and every obstacle
// drawn before it. Returns the obstacles (sources "<source>#k"). Identical inputs give
// identical outputs on every platform (the generator is std::mt19937_64 with a hand-written
// uniform mapping). Throws std::runtime_error naming how many could be placed when an
// obstacle cannot be placed within max_attempts draws, or std::invalid_argument for an
// unusable spec (empty region, lo > hi, non-positive sizes).
std::vector<Obstacle> draw_obstacles(const RandomiserSpec& spec, std::uint64_t seed, const std::vector<Obstacle>& avoid,
                                     const std::string& source);

}  // namespace saferpath::sim
