#include "plan_cache.h"

#include <algorithm>
#include <future>
#include <list>
#include <mutex>

namespace saferpath::route {
namespace {

bool same_settings(const PlannerSettings& a, const PlannerSettings& b) {
  return a.planner == b.planner && a.required_clearance == b.required_clearance && a.resolution == b.resolution &&
         a.range == b.range && a.goal_bias == b.goal_bias && a.max_iterations == b.max_iterations &&
         a.max_time == b.max_time && a.simplify == b.simplify && a.interpolation_step == b.interpolation_step &&
         a.bounds_margin == b.bounds_margin;
}

bool same_object(const std::weak_ptr<const PriorMap>& a, const std::shared_ptr<const PriorMap>& b) {
  return !a.owner_before(b) && !b.owner_before(a);
}

}  // namespace

bool operator==(const PlanKey& a, const PlanKey& b) {
  return a.start.x == b.start.x && a.start.y == b.start.y && a.goal.x == b.goal.x && a.goal.y == b.goal.y &&
         a.seed == b.seed && same_settings(a.settings, b.settings);
}

struct PlanCache::Impl {
  struct Entry {
    std::weak_ptr<const PriorMap> map;
    PlanKey key;
    std::shared_future<PlanResult> plan;
    std::uint64_t id;  // tells this entry from an equal one inserted later
  };
  std::size_t capacity;
  std::mutex mutex;
  std::list<Entry> entries;  // most recently used first
  std::uint64_t next_id = 0;

  void drop_expired() {
    entries.remove_if([](const Entry& e) { return e.map.expired(); });
  }
};

PlanCache::PlanCache(std::size_t capacity) : impl_(std::make_shared<Impl>()) {
  impl_->capacity = std::max<std::size_t>(1, capacity);
}

PlanCache& PlanCache::shared() {
  static PlanCache cache;
  return cache;
}

PlanResult PlanCache::get(const std::shared_ptr<const PriorMap>& map, const PlanKey& key,
                          const std::function<PlanResult()>& plan) {
  std::promise<PlanResult> promise;
  std::shared_future<PlanResult> result;
  bool mine = false;
  std::uint64_t id = 0;
  {
    const std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->drop_expired();
    auto& entries = impl_->entries;
    const auto found = std::find_if(entries.begin(), entries.end(),
                                    [&](const Impl::Entry& e) { return same_object(e.map, map) && e.key == key; });
    if (found != entries.end()) {
      entries.splice(entries.begin(), entries, found);
      result = found->plan;
    } else {
      result = promise.get_future().share();
      mine = true;
      id = impl_->next_id++;
      entries.push_front({map, key, result, id});
      if (entries.size() > impl_->capacity) entries.pop_back();
    }
  }
  if (mine) {
    try {
      promise.set_value(plan());
    } catch (...) {
      promise.set_exception(std::current_exception());  // for the callers waiting on it
      const std::lock_guard<std::mutex> lock(impl_->mutex);
      impl_->entries.remove_if([id](const Impl::Entry& e) { return e.id == id; });
      throw;
    }
  }
  return result.get();  // planned here, earlier, or by a concurrent caller
}

std::size_t PlanCache::size() {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->drop_expired();
  return impl_->entries.size();
}

}  // namespace saferpath::route
