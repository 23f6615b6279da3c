#include "route_planner.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "ompl_log_router.h"
#include "saferpath/random.h"

namespace saferpath::route {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::uint32_t seed32(std::uint64_t seed, const std::string& stream) {
  return static_cast<std::uint32_t>(derive_seed(seed, stream) >> 32);
}

Point2 to_point(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}

// How far along a→b (fraction in [0, 1]) the motion is known clear; 1 = all of it.
// Sphere tracing on the 1-Lipschitz clearance: from a checked point with excess e (clearance
// minus required), everything within e is clear, so the next check is max(e, resolution)
// ahead; consecutive checks p, q cover the stretch between them when e_p + e_q >= |p - q|.
double clear_fraction(const PriorMap& map, Point2 a, Point2 b, double required, double resolution) {
  const double length = norm(b - a);
  double previous = map.clearance(a) - required;
  if (!(previous >= 0.0)) return 0.0;
  if (length <= 0.0) return 1.0;
  double s = 0.0;
  while (s < length) {
    const double next = std::min(length, s + std::max(previous, resolution));
    const double here = map.clearance(a + (next / length) * (b - a)) - required;
    if (!(here >= 0.0) || previous + here < next - s) return s / length;
    s = next;
    previous = here;
  }
  return 1.0;
}

// Clearance-aware motion check (see segment_clear); replaces OMPL's discrete validator so the
// guarantee holds between check points too.
class ClearanceMotionValidator final : public ob::MotionValidator {
 public:
  ClearanceMotionValidator(const ob::SpaceInformationPtr& si, const PriorMap& map, double required, double resolution)
      : ob::MotionValidator(si), map_(map), required_(required), resolution_(resolution) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = clear_fraction(map_, to_point(s1), to_point(s2), required_, resolution_) >= 1.0;
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const double f = clear_fraction(map_, to_point(s1), to_point(s2), required_, resolution_);
    if (f >= 1.0) {
      ++valid_;
      return true;
    }
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, f, last_valid.first);
    last_valid.second = f;
    ++invalid_;
    return false;
  }

 private:
  const PriorMap& map_;
  double required_;
  double resolution_;
};

// A uniform R² sampler whose random stream is seeded by the plugin (not by OMPL's global
// seed generator).
class SeededSampler final : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

// OMPL planners keep their RNG as a protected member: seeding it here makes each planner
// instance deterministic without OMPL's process-wide RNG::setSeed.
class SeededRrtStar final : public og::RRTstar {
 public:
  SeededRrtStar(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::RRTstar(si) { rng_.setLocalSeed(seed); }
};
class SeededRrtSharp final : public og::RRTsharp {
 public:
  SeededRrtSharp(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::RRTsharp(si) { rng_.setLocalSeed(seed); }
};
class SeededSimplifier final : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, const ob::GoalPtr& goal, std::uint32_t seed)
      : og::PathSimplifier(si, goal) {
    rng_.setLocalSeed(seed);
  }
};

std::vector<Point2> vertices(const og::PathGeometric& path) {
  std::vector<Point2> out;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) out.push_back(to_point(path.getState(i)));
  return out;
}

bool polyline_clear(const PriorMap& map, const std::vector<Point2>& points, double required, double resolution) {
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    if (!segment_clear(map, points[i], points[i + 1], required, resolution)) return false;
  return !points.empty();
}

std::vector<Point2> interpolate(const std::vector<Point2>& points, double step) {
  std::vector<Point2> out{points.front()};
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Point2 a = points[i], b = points[i + 1];
    const int n = std::max(1, static_cast<int>(std::ceil(norm(b - a) / step)));
    for (int k = 1; k <= n; ++k) out.push_back(a + (static_cast<double>(k) / n) * (b - a));
  }
  return out;
}

double polyline_length(const std::vector<Point2>& points) {
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) length += norm(points[i + 1] - points[i]);
  return length;
}

Bounds2 planning_bounds(const PriorMap& map, Point2 start, Point2 goal, double margin) {
  Bounds2 b{{std::min(start.x, goal.x), std::min(start.y, goal.y)}, {std::max(start.x, goal.x), std::max(start.y, goal.y)}};
  const Bounds2 m = map.bounds();
  if (!m.empty() && is_finite(m.min) && is_finite(m.max)) b = b.united(m);
  return {{b.min.x - margin, b.min.y - margin}, {b.max.x + margin, b.max.y + margin}};
}

PlanResult failure(std::string message) {
  PlanResult r;
  r.message = std::move(message);
  return r;
}

}  // namespace

bool segment_clear(const PriorMap& map, Point2 a, Point2 b, double required, double resolution) {
  return clear_fraction(map, a, b, required, resolution) >= 1.0;
}

PlanResult plan_route(const PriorMap& map, Point2 start, Point2 goal, const PlannerSettings& settings,
                      std::uint64_t seed, const Logger& logger) {
  OmplLogScope log_scope(logger);
  std::ostringstream where;
  where << "from (" << start.x << ", " << start.y << ") to (" << goal.x << ", " << goal.y << ")";
  if (!is_finite(start) || !is_finite(goal)) return failure("non-finite start or goal " + where.str());
  const double c_start = map.clearance(start), c_goal = map.clearance(goal);
  if (!(c_start >= settings.required_clearance)) {
    std::ostringstream m;
    m << "the start is too close to a prior obstacle (clearance " << c_start << " m < required "
      << settings.required_clearance << " m)";
    return failure(m.str());
  }
  if (!(c_goal >= settings.required_clearance)) {
    std::ostringstream m;
    m << "the goal is too close to a prior obstacle (clearance " << c_goal << " m < required "
      << settings.required_clearance << " m)";
    return failure(m.str());
  }

  const Bounds2 bounds = planning_bounds(map, start, goal, settings.bounds_margin);
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds rb(2);
  rb.setLow(0, bounds.min.x);
  rb.setHigh(0, bounds.max.x);
  rb.setLow(1, bounds.min.y);
  rb.setHigh(1, bounds.max.y);
  space->setBounds(rb);
  // Every sampler OMPL allocates gets its own stream, numbered in allocation order (which is
  // deterministic for one planning call).
  auto allocations = std::make_shared<int>(0);
  space->setStateSamplerAllocator([seed, allocations](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(s, seed32(seed, "route/sampler/" + std::to_string((*allocations)++)));
  });

  auto si = std::make_shared<ob::SpaceInformation>(space);
  const double required = settings.required_clearance;
  const PriorMap* prior = &map;
  si->setStateValidityChecker([prior, required](const ob::State* s) {
    const double c = prior->clearance(to_point(s));
    return c >= required;  // false for NaN
  });
  si->setMotionValidator(std::make_shared<ClearanceMotionValidator>(si, map, required, settings.resolution));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> s(space), g(space);
  s[0] = start.x;
  s[1] = start.y;
  g[0] = goal.x;
  g[1] = goal.y;
  pdef->setStartAndGoalStates(s, g);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

  const std::uint32_t planner_seed = seed32(seed, "route/planner");
  std::shared_ptr<ob::Planner> planner;
  std::function<unsigned int()> iterations;
  if (settings.planner == "rrtsharp") {
    auto p = std::make_shared<SeededRrtSharp>(si, planner_seed);
    p->setGoalBias(settings.goal_bias);
    if (settings.range > 0.0) p->setRange(settings.range);
    iterations = [raw = p.get()] { return raw->numIterations(); };
    planner = p;
  } else {
    auto p = std::make_shared<SeededRrtStar>(si, planner_seed);
    p->setGoalBias(settings.goal_bias);
    if (settings.range > 0.0) p->setRange(settings.range);
    iterations = [raw = p.get()] { return raw->numIterations(); };
    planner = p;
  }
  planner->setProblemDefinition(pdef);
  planner->setup();

  const auto budget = static_cast<unsigned int>(settings.max_iterations);
  // The wall-clock cap, or none (max_time 0: the result depends on the seed only).
  auto clock_cap = [&settings] {
    return settings.max_time > 0.0 ? ob::timedPlannerTerminationCondition(settings.max_time)
                                   : ob::plannerNonTerminatingCondition();
  };
  const ob::PlannerTerminationCondition ptc = ob::plannerOrTerminationCondition(
      clock_cap(), ob::PlannerTerminationCondition([&iterations, budget] { return iterations() >= budget; }));
  const ob::PlannerStatus status = planner->solve(ptc);
  if (!pdef->hasExactSolution()) {
    std::ostringstream m;
    m << settings.planner << " found no collision-free route " << where.str() << " on the prior map within "
      << iterations() << " iterations (status: " << status.asString() << ", required clearance "
      << settings.required_clearance << " m)";
    return failure(m.str());
  }

  og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
  std::vector<Point2> points = vertices(path);
  if (settings.simplify && path.getStateCount() >= 3) {
    SeededSimplifier simplifier(si, pdef->getGoal(), seed32(seed, "route/simplifier"));
    og::PathGeometric simplified(path);
    simplifier.simplify(simplified, clock_cap());
    const std::vector<Point2> candidate = vertices(simplified);
    if (polyline_clear(map, candidate, required, settings.resolution) && norm(candidate.back() - goal) < 1e-9 &&
        norm(candidate.front() - start) < 1e-9) {
      points = candidate;
    } else {
      logger.warn("route: the simplified path failed the clearance check; using the planner's path");
    }
  }
  if (!polyline_clear(map, points, required, settings.resolution))
    return failure("the planned route failed the final clearance check " + where.str());

  PlanResult r;
  r.ok = true;
  r.path = interpolate(points, settings.interpolation_step);
  r.length = polyline_length(r.path);
  std::ostringstream m;
  m << settings.planner << ": route " << where.str() << ", " << r.length << " m, " << points.size()
    << " vertices after " << iterations() << " iterations";
  r.message = m.str();
  return r;
}

}  // namespace saferpath::route
