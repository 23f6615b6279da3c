// Out-of-line destructors: they anchor the vtables and type information of the stage
// interfaces in the core library, so that dynamic_cast works across plugin libraries.
#include "saferpath/depth_estimator.h"
#include "saferpath/guidance_source.h"
#include "saferpath/mission.h"
#include "saferpath/refiner.h"
#include "saferpath/safety_supervisor.h"
#include "saferpath/tracker.h"
#include "saferpath/traversability_mapper.h"

namespace saferpath {

Stage::~Stage() = default;
GuidanceSource::~GuidanceSource() = default;
DepthEstimator::~DepthEstimator() = default;
TraversabilityMapper::~TraversabilityMapper() = default;
Refiner::~Refiner() = default;
SafetySupervisor::~SafetySupervisor() = default;
Tracker::~Tracker() = default;
PriorMap::~PriorMap() = default;

const char* to_string(InterfaceKind kind) {
  switch (kind) {
    case InterfaceKind::kGuidance: return "guidance";
    case InterfaceKind::kDepth: return "depth";
    case InterfaceKind::kMapper: return "mapper";
    case InterfaceKind::kRefiner: return "refiner";
    case InterfaceKind::kSupervisor: return "supervisor";
    case InterfaceKind::kTracker: return "tracker";
  }
  return "?";
}

std::optional<InterfaceKind> parse_interface_kind(const std::string& text) {
  for (InterfaceKind k : kAllInterfaceKinds)
    if (text == to_string(k)) return k;
  return std::nullopt;
}

}  // namespace saferpath
