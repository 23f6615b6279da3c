// The process-wide memo of route plans: shared only for the same map object and an equal key,
// never outliving the map, planned once under concurrency, exceptions not kept.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>

#include "plan_cache.h"
#include "saferpath/sim/world_prior_map.h"

namespace saferpath::route {
namespace {

std::shared_ptr<const PriorMap> one_box_map() {
  return std::make_shared<sim::WorldPriorMap>(
      sim::World({}, {}, {sim::Obstacle::box({2.5, 0.0}, 1.0, 1.0, 0.0, 1.0, {}, sim::Layer::kPrior)}));
}

PlanKey key(std::uint64_t seed = 1) {
  PlanKey k;
  k.start = {0.0, 0.0};
  k.goal = {5.0, 0.0};
  k.seed = seed;
  return k;
}

// A "plan" that counts its calls and returns a path naming the call.
struct CountingPlanner {
  std::atomic<int> calls{0};
  PlanResult operator()() {
    const int n = ++calls;
    PlanResult r;
    r.ok = true;
    r.path = {{0.0, 0.0}, {static_cast<double>(n), 0.0}};
    return r;
  }
};

TEST(RoutePlanCache, TheSameMapObjectAndKeyPlanOnce) {
  PlanCache cache;
  CountingPlanner planner;
  const auto map = one_box_map();
  const PlanResult a = cache.get(map, key(), [&] { return planner(); });
  const PlanResult b = cache.get(map, key(), [&] { return planner(); });
  EXPECT_EQ(planner.calls, 1);
  ASSERT_EQ(b.path.size(), 2u);
  EXPECT_EQ(b.path[1].x, a.path[1].x);
}

TEST(RoutePlanCache, AnyDifferenceInKeyOrMapObjectPlansAgain) {
  PlanCache cache;
  CountingPlanner planner;
  const auto map = one_box_map(), equal_copy = one_box_map();
  cache.get(map, key(), [&] { return planner(); });
  cache.get(map, key(2), [&] { return planner(); });  // another seed
  PlanKey moved = key();
  moved.goal.y = 1e-12;
  cache.get(map, moved, [&] { return planner(); });  // another goal, however close
  PlanKey other_settings = key();
  other_settings.settings.max_iterations += 1;
  cache.get(map, other_settings, [&] { return planner(); });
  cache.get(equal_copy, key(), [&] { return planner(); });  // an equal map, but another object
  EXPECT_EQ(planner.calls, 5);
  EXPECT_EQ(cache.size(), 5u);
}

TEST(RoutePlanCache, EntriesDieWithTheirMap) {
  PlanCache cache;
  CountingPlanner planner;
  auto map = one_box_map();
  cache.get(map, key(), [&] { return planner(); });
  EXPECT_EQ(cache.size(), 1u);
  map.reset();
  EXPECT_EQ(cache.size(), 0u);
  // A new map (possibly at the freed address) is planned on afresh.
  const auto fresh = one_box_map();
  const PlanResult r = cache.get(fresh, key(), [&] { return planner(); });
  EXPECT_EQ(planner.calls, 2);
  EXPECT_EQ(r.path[1].x, 2.0);
}

TEST(RoutePlanCache, ConcurrentCallersWaitForOnePlan) {
  PlanCache cache;
  CountingPlanner planner;
  const auto map = one_box_map();
  std::vector<PlanResult> results(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < results.size(); ++t)
    threads.emplace_back([&, t] {
      results[t] = cache.get(map, key(), [&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the others arrive meanwhile
        return planner();
      });
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(planner.calls, 1);
  for (const PlanResult& r : results) EXPECT_EQ(r.path.at(1).x, 1.0);
}

TEST(RoutePlanCache, AThrowingPlanIsRethrownAndNotKept) {
  PlanCache cache;
  const auto map = one_box_map();
  EXPECT_THROW(cache.get(map, key(), []() -> PlanResult { throw std::runtime_error("planner broke"); }),
               std::runtime_error);
  EXPECT_EQ(cache.size(), 0u);
  CountingPlanner planner;
  EXPECT_TRUE(cache.get(map, key(), [&] { return planner(); }).ok);
  EXPECT_EQ(planner.calls, 1);
}

TEST(RoutePlanCache, KeepsAtMostItsCapacityDroppingTheLeastRecentlyUsed) {
  PlanCache cache(2);
  CountingPlanner planner;
  const auto map = one_box_map();
  cache.get(map, key(1), [&] { return planner(); });
  cache.get(map, key(2), [&] { return planner(); });
  cache.get(map, key(1), [&] { return planner(); });  // hit: key 1 is now the most recent
  cache.get(map, key(3), [&] { return planner(); });  // evicts key 2
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(planner.calls, 3);
  cache.get(map, key(1), [&] { return planner(); });
  EXPECT_EQ(planner.calls, 3);
  cache.get(map, key(2), [&] { return planner(); });
  EXPECT_EQ(planner.calls, 4);
}

}  // namespace
}  // namespace saferpath::route
