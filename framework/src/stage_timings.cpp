#include "saferpath/stage_timings.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace saferpath {

const char* to_string(PipelineStage stage) {
  switch (stage) {
    case PipelineStage::kGuidance: return "guidance";
    case PipelineStage::kMapper: return "mapper";
    case PipelineStage::kRefiner: return "refiner";
    case PipelineStage::kSupervisor: return "supervisor";
    case PipelineStage::kTracker: return "tracker";
  }
  return "?";
}

StageTimings::StageTimings(std::size_t capacity) : capacity_(capacity == 0 ? 1 : capacity) {}

void StageTimings::record(PipelineStage stage, double seconds) {
  const auto i = static_cast<std::size_t>(stage);
  std::vector<double>& s = samples_[i];
  if (s.size() < capacity_) {
    s.push_back(seconds);
  } else {
    s[next_[i]] = seconds;
    next_[i] = (next_[i] + 1) % capacity_;
  }
  last_[i] = seconds;
}

std::size_t StageTimings::count(PipelineStage stage) const {
  return samples_[static_cast<std::size_t>(stage)].size();
}

double StageTimings::last(PipelineStage stage) const { return last_[static_cast<std::size_t>(stage)]; }

double StageTimings::mean(PipelineStage stage) const {
  const std::vector<double>& s = samples(stage);
  return s.empty() ? 0.0 : std::accumulate(s.begin(), s.end(), 0.0) / static_cast<double>(s.size());
}

double StageTimings::quantile(PipelineStage stage, double q) const {
  std::vector<double> s = samples(stage);
  if (s.empty()) return 0.0;
  std::sort(s.begin(), s.end());
  const double position = std::clamp(q, 0.0, 1.0) * static_cast<double>(s.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(position));
  const std::size_t hi = std::min(lo + 1, s.size() - 1);
  return s[lo] + (position - static_cast<double>(lo)) * (s[hi] - s[lo]);
}

const std::vector<double>& StageTimings::samples(PipelineStage stage) const {
  return samples_[static_cast<std::size_t>(stage)];
}

void StageTimings::clear() {
  for (auto& s : samples_) s.clear();
  next_.fill(0);
  last_.fill(0.0);
}

}  // namespace saferpath
