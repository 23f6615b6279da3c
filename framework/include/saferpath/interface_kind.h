#pragma once
// The six stage interfaces a plugin can implement, and their common base.

#include <optional>
#include <string>

namespace saferpath {

enum class InterfaceKind {
  kGuidance,    // GuidanceSource
  kDepth,       // DepthEstimator
  kMapper,      // TraversabilityMapper
  kRefiner,     // Refiner
  kSupervisor,  // SafetySupervisor
  kTracker,     // Tracker
};

// "guidance", "depth", "mapper", "refiner", "supervisor", "tracker": the names used in
// configuration files and on the command line.
const char* to_string(InterfaceKind kind);
std::optional<InterfaceKind> parse_interface_kind(const std::string& text);

// All kinds, in pipeline order.
inline constexpr InterfaceKind kAllInterfaceKinds[] = {
    InterfaceKind::kGuidance, InterfaceKind::kDepth,      InterfaceKind::kMapper,
    InterfaceKind::kRefiner,  InterfaceKind::kSupervisor, InterfaceKind::kTracker};

// Base of every stage interface. A stage object is used by one thread at a time; distinct
// objects may run concurrently (the experiment runner runs trials in parallel).
class Stage {
 public:
  virtual ~Stage();
  Stage() = default;
  Stage(const Stage&) = delete;
  Stage& operator=(const Stage&) = delete;

  // Forgets all state carried between calls (queues, warm starts, hysteresis), as at
  // construction. Called at the start of every episode/trial.
  virtual void reset() {}
};

}  // namespace saferpath
