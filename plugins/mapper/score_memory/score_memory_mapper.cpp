// `score_memory` mapper: wraps a per-frame mapper (by default `tsm`) and remembers its last
// fields with their capture poses, so that the floor the camera no longer sees — beside the
// robot while it passes an obstacle, or in front of it below the image — keeps the score it had
// when it was last in view (docs/algorithms.md, "Score memory"). A step beyond the paper, whose
// TSM has no memory.
#include <cmath>
#include <deque>
#include <memory>

#include "memory_score_field.h"
#include "saferpath/plugin.h"
#include "saferpath/traversability_mapper.h"

namespace saferpath {
namespace {

class ScoreMemoryMapper final : public TraversabilityMapper {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_plugin("mapper", InterfaceKind::kMapper, "tsm", "The per-frame mapper whose fields are remembered");
    s.add_int("frames", 6, "Earlier fields kept (newest first answers a point the current frame does not see)")
        .range(1, 100);
    s.add_double("max_age", 4.0, "Fields captured longer ago than this are forgotten").unit("s").greater_than(0);
    s.add_double("max_travel", 3.0, "Fields captured farther away than this (odometry drift) are forgotten")
        .unit("m").greater_than(0);
    return s;
  }

  ScoreMemoryMapper(const Parameters& p, const PluginContext& context)
      : inner_(context.create<TraversabilityMapper>(p.get_plugin("mapper"), "mapper")),
        frames_(static_cast<std::size_t>(p.get_int("frames"))),
        max_age_(p.get_double("max_age")),
        max_travel_(p.get_double("max_travel")) {}

  void reset() override {
    inner_->reset();
    history_.clear();
  }

  std::shared_ptr<const ScoreField> map(const Observation& observation) override {
    std::shared_ptr<const ScoreField> current = inner_->map(observation);
    if (current == nullptr) return current;
    const Pose2& here = observation.state.pose;
    const double now = observation.time;
    // Forget what is too old, too far, from a "future" (time went back: a new episode without
    // reset), or captured at a non-finite pose.
    std::vector<memory::PastField> past;
    std::deque<Entry> kept;
    for (const Entry& e : history_) {
      const bool young = std::isfinite(now) && e.time <= now && now - e.time <= max_age_;
      const bool near = is_finite(here) && is_finite(e.capture) && norm(here.position() - e.capture.position()) <= max_travel_;
      if (young && near) kept.push_back(e);
    }
    history_.swap(kept);
    for (const Entry& e : history_) past.push_back({e.field, e.capture});  // newest first
    auto field = std::make_shared<const memory::MemoryScoreField>(current, here, std::move(past));
    if (std::isfinite(now) && is_finite(here)) {
      history_.push_front({current, here, now});
      if (history_.size() > frames_) history_.pop_back();
    }
    return field;
  }

 private:
  struct Entry {
    std::shared_ptr<const ScoreField> field;
    Pose2 capture;
    double time;
  };
  std::unique_ptr<TraversabilityMapper> inner_;
  std::size_t frames_;
  double max_age_, max_travel_;
  std::deque<Entry> history_;  // newest first, at most frames_
};

}  // namespace
}  // namespace saferpath

SAFERPATH_REGISTER_PLUGIN(saferpath::ScoreMemoryMapper, "score_memory",
                          "A per-frame mapper plus a short-term memory of its fields (odometry-aligned) for what the camera no longer sees")
