#pragma once
// What a plugin receives besides its parameters.

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>

#include "saferpath/interface_kind.h"
#include "saferpath/logger.h"
#include "saferpath/mission.h"
#include "saferpath/parameters.h"
#include "saferpath/robot_description.h"

namespace saferpath {

class PluginRegistry;

// Whether a wall-clock or CPU-time limit may end a plugin's computation.
//   kEnforced:    yes (deployment, replay, and simulations that model compute latency): a
//                 solver's time limit is a real-time safety net, and where it binds the answer
//                 depends on the machine's speed and load.
//   kBudgetsOnly: no: the run's results must depend on its configuration and seed only
//                 (simulated experiments without the measured-latency model). Plugins end
//                 their computations on iteration/evaluation budgets alone and ignore their
//                 time-limit parameters (which stay validated).
enum class TimeLimits { kEnforced, kBudgetsOnly };

// Construction context of one plugin instance. Valid for the duration of the factory call;
// copy what you keep (the robot description and registry outlive the plugin).
struct PluginContext {
  const RobotDescription* robot = nullptr;     // never null when given to a factory
  Logger logger;                               // component = `instance`
  std::uint64_t seed = 0;                      // this instance's own seed (see derive_seed)
  const PluginRegistry* registry = nullptr;    // for sub-plugins; never null in a factory
  std::string instance;                        // key path of the block, e.g. "pipeline.mapper"
  const MissionContext* mission = nullptr;     // the run's task (start, goal, prior map); may be null
  TimeLimits time_limits = TimeLimits::kEnforced;  // see TimeLimits; inherited by sub-plugins

  // Creates the sub-plugin selected by `block` (a kPlugin parameter of this plugin), named
  // "<instance>.<child>" (just `child` when `instance` is empty: a root context), with the
  // seed derive_seed(seed, child) and the logger "<component>.<child>/<plugin>"; the robot,
  // registry, mission and time limits are this context's. The pipeline creates its five stages
  // this way from a root context (seed = the run seed, children "pipeline.<stage>"). Throws
  // PluginError.
  std::unique_ptr<Stage> create_stage(const PluginBlock& block, const std::string& child) const;

  template <class T>
  std::unique_ptr<T> create(const PluginBlock& block, const std::string& child) const {
    static_assert(std::is_base_of_v<Stage, T>, "T must be a stage interface");
    std::unique_ptr<Stage> stage = create_stage(block, child);
    T* typed = dynamic_cast<T*>(stage.get());
    if (typed == nullptr) throw_wrong_interface(block, T::kKind);
    stage.release();
    return std::unique_ptr<T>(typed);
  }

 private:
  [[noreturn]] static void throw_wrong_interface(const PluginBlock& block, InterfaceKind expected);
};

}  // namespace saferpath
