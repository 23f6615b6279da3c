#include "saferpath/sim/latency.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace saferpath::sim {

double LatencyModel::delay_for(double compute_time) const {
  switch (kind) {
    case Kind::kNone:
      return 0.0;
    case Kind::kFixed:
      return delay;
    case Kind::kMeasured: {
      const double c = std::isfinite(compute_time) ? std::max(compute_time, 0.0) : 0.0;
      return delay + compute_scale * c;
    }
  }
  return 0.0;
}

LatencyModel LatencyModel::from_parameters(const Parameters& p) {
  LatencyModel m;
  const std::string& kind = p.get_enum("model");
  m.kind = kind == "none" ? Kind::kNone : kind == "fixed" ? Kind::kFixed : Kind::kMeasured;
  m.delay = p.get_double("delay");
  m.compute_scale = p.get_double("compute_scale");
  return m;
}

ParameterSchema latency_schema() {
  ParameterSchema s;
  s.add_enum("model", "none", {"none", "fixed", "measured"},
             "none: commands act at once; fixed: after `delay`; measured: after delay + compute_scale × compute time");
  s.add_double("delay", 0.0, "Fixed delay (fixed), or transport delay added to the compute time (measured)")
      .unit("s")
      .at_least(0);
  s.add_double("compute_scale", 1.0, "Factor on the measured compute time (e.g. 3 for a 3× slower computer)")
      .at_least(0);
  return s;
}

CommandQueue::CommandQueue(LatencyModel model, Command initial) : model_(model), current_(initial) {
  if (!(std::isfinite(model_.delay) && model_.delay >= 0.0 && std::isfinite(model_.compute_scale) &&
        model_.compute_scale >= 0.0))
    throw std::invalid_argument("latency: delay and compute_scale must be finite and >= 0");
}

double CommandQueue::push(const Command& command, double time, double compute_time) {
  if (!std::isfinite(time)) throw std::invalid_argument("latency: the command time must be finite");
  const double effective = time + model_.delay_for(compute_time);
  Timed item{command, time, effective};
  // Keep the queue sorted by effective time; equal times keep push order.
  auto at = std::upper_bound(queue_.begin(), queue_.end(), effective,
                             [](double e, const Timed& t) { return e < t.effective_at; });
  queue_.insert(at, item);
  return effective;
}

Command CommandQueue::active(double time) {
  while (!queue_.empty() && queue_.front().effective_at <= time) {
    const Timed& t = queue_.front();
    if (t.computed_at >= current_computed_at_) {  // otherwise stale: a later decision already acts
      current_ = t.command;
      current_computed_at_ = t.computed_at;
    }
    queue_.pop_front();
  }
  return current_;
}

}  // namespace saferpath::sim
