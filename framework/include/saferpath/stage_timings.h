#pragma once
// Wall-time statistics per pipeline stage.

#include <array>
#include <cstddef>
#include <vector>

namespace saferpath {

enum class PipelineStage { kGuidance = 0, kMapper, kRefiner, kSupervisor, kTracker };
inline constexpr std::size_t kPipelineStageCount = 5;
const char* to_string(PipelineStage stage);

// Keeps the most recent `capacity` samples (seconds) of each stage. Not thread-safe.
class StageTimings {
 public:
  explicit StageTimings(std::size_t capacity = 100000);

  void record(PipelineStage stage, double seconds);
  std::size_t count(PipelineStage stage) const;      // samples kept
  double last(PipelineStage stage) const;            // 0 when none
  double mean(PipelineStage stage) const;            // 0 when none
  // q-quantile (q in [0, 1], linear interpolation between order statistics); 0 when none.
  double quantile(PipelineStage stage, double q) const;
  const std::vector<double>& samples(PipelineStage stage) const;  // in ring order
  void clear();

 private:
  std::size_t capacity_;
  std::array<std::vector<double>, kPipelineStageCount> samples_;
  std::array<std::size_t, kPipelineStageCount> next_{};
  std::array<double, kPipelineStageCount> last_{};
};

}  // namespace saferpath
