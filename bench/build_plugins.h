#pragma once
// The registry of the build tree's plugins, for benchmarks that create plugins by name.

#include "saferpath/logger.h"
#include "saferpath/plugin_registry.h"

namespace saferpath::bench {

// Every plugin of SAFERPATH_BUILD_PLUGIN_DIR, loaded once (silent logger); never destroyed, so
// that plugins created from it stay valid until exit.
inline const PluginRegistry& build_plugins() {
  static const PluginRegistry* registry = [] {
    auto* r = new PluginRegistry(Logger(LogLevel::kOff));
    r->load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
    return r;
  }();
  return *registry;
}

}  // namespace saferpath::bench
