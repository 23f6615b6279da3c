// saferpath plugins list | plugins describe NAME | config reference
#include <iostream>
#include <set>

#include "commands.h"
#include "exit_codes.h"
#include "saferpath/config_validation.h"
#include "saferpath/pipeline_document.h"
#include "saferpath/plugin_registry.h"
#include "schema_tables.h"

namespace saferpath::cli {
namespace {

// Loads the search path — with `--config FILE`, that file's plugin_paths too; load problems
// are printed (stderr) by the registry's logger.
PluginRegistry load_registry(const Arguments& args) {
  PluginRegistry registry(Logger(LogLevel::kWarn));
  std::vector<std::string> config_paths;
  if (args.has("--config")) config_paths = plugin_paths_of(ConfigLoader().load_file(args.value("--config")));
  registry.load_directories(PluginRegistry::search_path(config_paths));
  return registry;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

int with_load_failures(const PluginRegistry& registry, int code) {
  const std::size_t n = registry.failures().size();
  if (n == 0 || code != kExitOk) return code;
  std::cerr << "saferpath: " << n << " plugin librar" << (n == 1 ? "y" : "ies")
            << " on the plugin path failed to load (see above); exit code 3\n";
  return kExitPluginError;
}

int plugins_list(const Arguments& args) {
  const PluginRegistry registry = load_registry(args);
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
  const PluginRegistry registry = load_registry(args);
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
    std::string message = "no " + (only ? std::string(to_string(*only)) + " " : std::string()) + "plugin named '" + name + "'";
    const std::string near = nearest_name(name, all);
    if (!near.empty()) message += "; did you mean '" + near + "'?";
    if (only)
      for (InterfaceKind kind : kAllInterfaceKinds)
        if (kind != *only && registry.find(kind, name) != nullptr)
          message += std::string("; '") + name + "' is a " + to_string(kind) + " plugin (--interface " +
                     to_string(kind) + ")";
    message += "; searched: " + joined(registry.searched_folders());
    if (!registry.missing_folders().empty()) message += " (missing: " + joined(registry.missing_folders()) + ")";
    std::cerr << "saferpath: " << message << " (see `saferpath plugins list`)\n";
    return kExitPluginError;
  }
  return with_load_failures(registry, kExitOk);
}

int config_reference(const Arguments& args) {
  const PluginRegistry registry = load_registry(args);
  std::cout << configuration_reference(registry);
  return with_load_failures(registry, kExitOk);
}

}  // namespace saferpath::cli
