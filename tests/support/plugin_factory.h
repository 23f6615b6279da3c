#pragma once
// Creating a plugin from a YAML block in tests and benchmarks, as the pipeline would.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "saferpath/config_validation.h"
#include "saferpath/mission.h"
#include "saferpath/plugin_registry.h"

namespace saferpath::test {

// Creates a plugin of interface T from `yaml` (`{plugin: NAME, ...}` or `NAME`): validated
// against its schema (ConfigError otherwise), constructed with `robot`, `seed`, `mission`
// (may be null), `time_limits` and a silent logger. Throws std::logic_error when NAME is not a T.
template <class T>
std::unique_ptr<T> make_plugin(const PluginRegistry& registry, const RobotDescription& robot, const std::string& yaml,
                               std::uint64_t seed, const MissionContext* mission = nullptr,
                               TimeLimits time_limits = TimeLimits::kEnforced) {
  DiagnosticList diagnostics;
  const std::string key = to_string(T::kKind);
  const PluginBlock block = ParameterValidator(&registry).validate_plugin(ConfigLoader().load_string(yaml, "test.yaml"),
                                                                          T::kKind, key, diagnostics);
  diagnostics.throw_if_any();
  PluginContext context;
  context.robot = &robot;
  context.registry = &registry;
  context.seed = seed;
  context.mission = mission;
  context.time_limits = time_limits;
  context.instance = key;
  context.logger = Logger(LogLevel::kOff);
  std::unique_ptr<Stage> stage = registry.create(block, context);
  T* typed = dynamic_cast<T*>(stage.get());
  if (typed == nullptr) throw std::logic_error("'" + block.plugin + "' is not a " + key + " plugin");
  stage.release();
  return std::unique_ptr<T>(typed);
}

}  // namespace saferpath::test
