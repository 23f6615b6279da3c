// saferpath plugins list | plugins describe NAME | config reference
#include <iostream>
#include <set>

#include "commands.h"
#include "exit_codes.h"
#include "saferpath/config_validation.h"
#include "saferpath/plugin_registry.h"
#include "schema_tables.h"

namespace saferpath::cli {
namespace {

// Loads the search path; load problems are printed (stderr) by the registry's logger.
PluginRegistry load_registry() {
  PluginRegistry registry(Logger(LogLevel::kError));
  registry.load_directories(PluginRegistry::search_path());
  return registry;
}

}  // namespace

int with_load_failures(const PluginRegistry& registry, int code) {
  const std::size_t n = registry.failures().size();
  if (n == 0 || code != kExitOk) return code;
  std::cerr << "saferpath: " << n << " plugin librar" << (n == 1 ? "y" : "ies")
            << " on the plugin path failed to load (see above); exit code 3\n";
  return kExitPluginError;
}

int plugins_list(const Arguments&) {
  const PluginRegistry registry = load_registry();
  for (InterfaceKind kind : kAllInterfaceKinds) {
    const auto plugins = registry.list(kind);
    std::cout << to_string(kind) << ":\n";
    if (plugins.empty()) std::cout << "  (none)\n";
    std::size_t width = 0;
    for (const PluginInfo* p : plugins) width = std::max(width, p->name.size());
    for (const PluginInfo* p : plugins)
      std::cout << "  " << p->name << std::string(width - p->name.size() + 2, ' ') << p->description << "\n";
  }
  std::cout << "\nlibraries:\n";
  for (const LibraryInfo& l : registry.libraries())
    std::cout << "  " << l.path << "  (framework " << l.framework_version << ", ABI " << l.abi_major << "."
              << l.abi_minor << ")\n";
  return with_load_failures(registry, kExitOk);
}

int plugins_describe(const Arguments& args) {
  if (args.positional.size() != 1) throw UsageError("plugins describe takes one plugin NAME");
  const std::string& name = args.positional[0];
  const PluginRegistry registry = load_registry();
  std::optional<InterfaceKind> only;
  if (args.has("--interface")) {
    only = parse_interface_kind(args.value("--interface"));
    if (!only) throw UsageError("--interface must be one of: guidance, depth, mapper, refiner, supervisor, tracker");
  }
  bool found = false;
  std::vector<std::string> all;
  for (InterfaceKind kind : kAllInterfaceKinds) {
    if (only && *only != kind) continue;
    for (const std::string& n : registry.names(kind)) all.push_back(n);
    const PluginInfo* p = registry.find(kind, name);
    if (p == nullptr) continue;
    if (found) std::cout << "\n";
    found = true;
    std::cout << to_string(kind) << " plugin '" << p->name << "': " << p->description << "\n"
              << "library: " << p->library << "\n\n"
              << schema_text_table(p->schema);
  }
  if (!found) {
    std::string message = "no plugin named '" + name + "'";
    const std::string near = nearest_name(name, all);
    if (!near.empty()) message += "; did you mean '" + near + "'?";
    std::cerr << "saferpath: " << message << " (see `saferpath plugins list`)\n";
    return kExitPluginError;
  }
  return with_load_failures(registry, kExitOk);
}

int config_reference(const Arguments&) {
  const PluginRegistry registry = load_registry();
  std::cout << configuration_reference(registry);
  return with_load_failures(registry, kExitOk);
}

}  // namespace saferpath::cli
