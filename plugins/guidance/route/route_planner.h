#pragma once
// Plans one collision-free route on a PriorMap with OMPL (RRT* or RRT#, R² state space).

#include <cstdint>
#include <string>
#include <vector>

#include "saferpath/geometry.h"
#include "saferpath/logger.h"
#include "saferpath/mission.h"

namespace saferpath::route {

// The planner's settings. No defaults here for what the route plugin's schema declares
// (route_parameters.h: planner_defaults()); bounds_margin is a constant of the planner.
struct PlannerSettings {
  std::string planner;              // "rrtstar" or "rrtsharp"
  double required_clearance{};      // metres: a state is valid when prior clearance >= this
  double resolution{};              // metres between clearance checks along a motion, > 0
  double range{};                   // metres: planner's maximum extension (0 = OMPL's default)
  double goal_bias{};               // probability of sampling the goal
  std::int64_t max_iterations{};    // planner iterations (the deterministic budget)
  double max_time{};                // seconds: wall-clock cap (ends the search only if hit first); 0 = none
  bool simplify{};                  // OMPL PathSimplifier (shortcut, B-spline) afterwards
  double interpolation_step{};      // metres between the returned path points
  double bounds_margin = 1.0;       // metres added around map bounds, start and goal (not a parameter)
};

struct PlanResult {
  bool ok = false;
  std::vector<Point2> path;  // odom frame, start first, goal last, points <= interpolation_step apart
  double length = 0.0;       // metres
  std::string message;       // why it failed, or a summary
};

// True when the straight segment a→b keeps prior clearance >= `required` everywhere. Sound
// for a 1-Lipschitz clearance (a true distance field): checked points p, q with clearances
// cp, cq cover the stretch between them when (cp - required) + (cq - required) >= |p - q|;
// checks are spaced by the spare clearance, at least `resolution` apart. Conservative: a
// stretch with less than resolution / 2 to spare may be rejected although it is clear.
bool segment_clear(const PriorMap& map, Point2 a, Point2 b, double required, double resolution);

// Plans from `start` to `goal` on `map`. Deterministic for a given `seed` when the iteration
// budget ends the search (every random stream of the planner, its samplers and the simplifier
// is seeded from `seed`; OMPL's global seed is not touched). OMPL's messages go to `logger`.
// Never throws for planning failures (ok = false with a message).
PlanResult plan_route(const PriorMap& map, Point2 start, Point2 goal, const PlannerSettings& settings,
                      std::uint64_t seed, const Logger& logger);

}  // namespace saferpath::route
