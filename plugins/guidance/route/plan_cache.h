#pragma once
// A process-wide memo of route plans, so that the methods of one trial (one prior map object,
// the same start, goal, settings and seed) plan once instead of once each.

#include <cstdint>
#include <functional>
#include <memory>

#include "route_planner.h"
#include "saferpath/mission.h"

namespace saferpath::route {

// What a plan depends on besides the prior map (route_planner.h: a plan is a function of
// these and the map as long as the iteration budget, not a time cap, ends the search).
struct PlanKey {
  Point2 start, goal;
  PlannerSettings settings;
  std::uint64_t seed = 0;
};

// True when every field is equal (exact comparison of the doubles).
bool operator==(const PlanKey& a, const PlanKey& b);

// Plans shared between callers. An entry is found only for the same prior map *object* (not an
// equal copy) with an equal key, and dies with that map: it never outlives the map it was
// planned on, so a map freed and another allocated at its address is never confused with it.
// At most `capacity` live entries are kept (the least recently used goes first).
//
// Thread-safe. Concurrent callers with an equal key wait for the first one's plan instead of
// planning again; a plan that throws rethrows in every waiting caller and is not kept.
class PlanCache {
 public:
  explicit PlanCache(std::size_t capacity = 32);

  // The one shared by the `route` plugins of the process.
  static PlanCache& shared();

  // The plan of (`map`, `key`): the cached one, or plan() (then kept). `map` must not be null.
  PlanResult get(const std::shared_ptr<const PriorMap>& map, const PlanKey& key,
                 const std::function<PlanResult()>& plan);

  // Live entries (expired ones are dropped first).
  std::size_t size();

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace saferpath::route
