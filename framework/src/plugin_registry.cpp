#include "saferpath/plugin_registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "elf_check.h"
#include "saferpath/config_validation.h"
#include "saferpath/random.h"

namespace saferpath {
namespace fs = std::filesystem;
namespace {

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

std::string qualified(InterfaceKind kind, const std::string& name) {
  return std::string(to_string(kind)) + " '" + name + "'";
}

}  // namespace

PluginRegistry::PluginRegistry(Logger logger) : logger_(logger.child("plugins")) {}

void PluginRegistry::register_entry(PluginInfo info) {
  const auto key = std::make_pair(info.kind, info.name);
  const auto existing = plugins_.find(key);
  if (existing != plugins_.end()) {
    duplicates_[key].push_back(info.library);
    const std::string message = "duplicate plugin " + qualified(info.kind, info.name) + ": provided by both " +
                                existing->second.library + " and " + info.library +
                                "; remove one of them from the plugin path";
    throw PluginLoadError(PluginLoadError::Reason::kDuplicate, info.library, message);
  }
  plugins_.emplace(key, std::move(info));
}

void PluginRegistry::add(PluginInfo info) {
  if (info.library.empty()) info.library = "<built-in>";
  register_entry(std::move(info));
}

void PluginRegistry::load_library(const std::string& path) {
  std::error_code ec;
  const std::string real = fs::exists(path, ec) ? fs::canonical(path, ec).string() : path;
  if (std::find(loaded_real_paths_.begin(), loaded_real_paths_.end(), real) != loaded_real_paths_.end()) return;

  // A truncated or foreign file would fault inside dlopen (SIGBUS) instead of failing there.
  if (fs::is_regular_file(path, ec)) {
    const std::string problem = detail::elf_problem(path);
    if (!problem.empty())
      throw PluginLoadError(PluginLoadError::Reason::kBroken, path,
                            "broken plugin library " + path + ": " + problem + "; rebuild it or remove it from the plugin path");
  }
  dlerror();
  // Never dlclose'd: schemas, factories and objects of the library stay valid for the process.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw PluginLoadError(PluginLoadError::Reason::kOpenFailed, path,
                          "cannot load plugin library " + path + ": dlopen failed: " + (why ? why : "unknown error"));
  }
  loaded_real_paths_.push_back(real);
  dlerror();
  void* symbol = dlsym(handle, SAFERPATH_MANIFEST_SYMBOL);
  if (symbol == nullptr) {
    throw PluginLoadError(PluginLoadError::Reason::kNotAPlugin, path,
                          "not a SaferPath plugin: " + path + " has no '" SAFERPATH_MANIFEST_SYMBOL
                          "' symbol (build it with saferpath_add_plugin())");
  }
  const auto manifest_function = reinterpret_cast<SaferpathManifestFunction>(symbol);
  const SaferpathPluginManifest* m = manifest_function();
  if (m == nullptr)
    throw PluginLoadError(PluginLoadError::Reason::kBadManifest, path, "plugin library " + path + " returned no manifest");

  const auto text = [](const char* s) { return std::string(s ? s : "?"); };
  const std::string host = "ABI " + std::to_string(SAFERPATH_ABI_MAJOR) + "." + std::to_string(SAFERPATH_ABI_MINOR) +
                           " (framework " SAFERPATH_VERSION_STRING ", " SAFERPATH_STDLIB_ID ")";
  if (m->struct_size != sizeof(SaferpathPluginManifest) || m->struct_align != alignof(SaferpathPluginManifest)) {
    throw PluginLoadError(PluginLoadError::Reason::kAbiMismatch, path,
                          "plugin library " + path + " has an incompatible manifest layout (size " +
                              std::to_string(m->struct_size) + ", align " + std::to_string(m->struct_align) +
                              "; this host expects size " + std::to_string(sizeof(SaferpathPluginManifest)) +
                              ", align " + std::to_string(alignof(SaferpathPluginManifest)) + ")");
  }
  const std::string plugin_side = "ABI " + std::to_string(m->abi_major) + "." + std::to_string(m->abi_minor) +
                                  " (framework " + text(m->framework_version) + ", " + text(m->standard_library) + ")";
  if (m->abi_major != SAFERPATH_ABI_MAJOR || m->abi_minor > SAFERPATH_ABI_MINOR ||
      text(m->standard_library) != SAFERPATH_STDLIB_ID) {
    throw PluginLoadError(PluginLoadError::Reason::kAbiMismatch, path,
                          "plugin library " + path + " was built for SaferPath " + plugin_side +
                              ", but this host is SaferPath " + host + "; rebuild the plugin against this SDK");
  }
  if (m->entries == nullptr)
    throw PluginLoadError(PluginLoadError::Reason::kBadManifest, path, "plugin library " + path + " lists no entries");
  if (text(m->compiler) != SAFERPATH_COMPILER_ID)
    logger_.debug("plugin library ", path, " was built by ", text(m->compiler), ", this host by " SAFERPATH_COMPILER_ID);

  const auto& entries = *static_cast<const std::vector<PluginEntry>*>(m->entries);
  LibraryInfo library{path, text(m->framework_version), text(m->compiler), m->abi_major, m->abi_minor, {}};
  std::vector<std::string> duplicate_messages;
  for (const PluginEntry& e : entries) {
    if (e.name.empty() || e.schema == nullptr || !e.factory)
      throw PluginLoadError(PluginLoadError::Reason::kBadManifest, path,
                            "plugin library " + path + " has an entry without name, schema or factory");
    PluginInfo info{e.kind, e.name, e.description, path, ParameterSchema{}, e.factory};
    try {
      info.schema = e.schema();
    } catch (const std::exception& ex) {
      throw PluginLoadError(PluginLoadError::Reason::kBadManifest, path,
                            "plugin " + qualified(e.kind, e.name) + " in " + path + ": schema() threw: " + ex.what());
    }
    try {
      register_entry(std::move(info));
      library.plugins.push_back(std::string(to_string(e.kind)) + "/" + e.name);
    } catch (const PluginLoadError& dup) {
      duplicate_messages.push_back(dup.what());
    }
  }
  libraries_.push_back(std::move(library));
  if (!duplicate_messages.empty()) {
    std::string all;
    for (const std::string& s : duplicate_messages) all += (all.empty() ? "" : "\n") + s;
    throw PluginLoadError(PluginLoadError::Reason::kDuplicate, path, all);
  }
}

void PluginRegistry::load_directories(const std::vector<std::string>& directories) {
  const std::string builtin = builtin_plugin_dir();
  for (const std::string& dir : directories) {
    std::error_code ec;
    if (std::find(searched_.begin(), searched_.end(), dir) == searched_.end()) searched_.push_back(dir);
    if (dir.empty() || !fs::is_directory(dir, ec)) {
      if (std::find(missing_.begin(), missing_.end(), dir) == missing_.end()) {
        missing_.push_back(dir);
        if (dir == builtin) {
          logger_.debug("plugin folder ", dir, " does not exist; skipped");
        } else {
          logger_.warn("plugin folder '", dir, "' does not exist; skipped");
        }
      }
      continue;
    }
    std::vector<std::string> files;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
      if (e.is_regular_file(ec) && e.path().extension() == ".so") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    for (const std::string& f : files) {
      try {
        load_library(f);
      } catch (const PluginLoadError& e) {
        logger_.error(e.what());
        failures_.push_back(e);
      }
    }
  }
}

const PluginInfo* PluginRegistry::find(InterfaceKind kind, const std::string& name) const {
  const auto it = plugins_.find({kind, name});
  return it == plugins_.end() ? nullptr : &it->second;
}

const PluginInfo& PluginRegistry::get(InterfaceKind kind, const std::string& name) const {
  const auto dup = duplicates_.find({kind, name});
  if (dup != duplicates_.end()) {
    const PluginInfo& first = plugins_.at({kind, name});
    throw PluginError("plugin " + qualified(kind, name) + " is provided by more than one library: " + first.library +
                      " and " + join(dup->second) + "; remove all but one from the plugin path");
  }
  if (const PluginInfo* info = find(kind, name)) return *info;
  const std::vector<std::string> available = names(kind);
  std::string message = std::string("no ") + to_string(kind) + " plugin named '" + name + "'";
  message += available.empty() ? std::string("; no ") + to_string(kind) + " plugins are loaded"
                               : std::string("; available ") + to_string(kind) + " plugins: " + join(available);
  const std::string near = nearest_name(name, available);
  if (!near.empty()) message += "; did you mean '" + near + "'?";
  for (InterfaceKind other : kAllInterfaceKinds)
    if (other != kind && find(other, name) != nullptr)
      message += std::string("; '") + name + "' is a " + to_string(other) + " plugin";
  if (!searched_.empty()) {
    message += "; searched: " + join(searched_);
    if (!missing_.empty()) message += " (missing: " + join(missing_) + ")";
  }
  throw PluginError(message);
}

std::vector<const PluginInfo*> PluginRegistry::list(std::optional<InterfaceKind> kind) const {
  std::vector<const PluginInfo*> out;
  for (const auto& [key, info] : plugins_)
    if (!kind || key.first == *kind) out.push_back(&info);
  return out;  // std::map order: by interface (enum order), then name
}

std::vector<std::string> PluginRegistry::names(InterfaceKind kind) const {
  std::vector<std::string> out;
  for (const auto& [key, info] : plugins_)
    if (key.first == kind) out.push_back(key.second);
  return out;
}

std::unique_ptr<Stage> PluginRegistry::create_named(InterfaceKind kind, const std::string& name,
                                                    const std::string& parameters_yaml, const PluginContext& context,
                                                    const std::string& source) const {
  if (context.robot == nullptr) throw PluginError("creating plugin '" + name + "': the context has no robot");
  ConfigNode node = parameters_yaml.empty() ? ConfigNode::map({source, 0, 0})
                                            : ConfigLoader().load_string(parameters_yaml, source);
  if (node.is_null()) node = ConfigNode::map({source, 0, 0});
  if (!node.is_map())
    throw ConfigError(ConfigDiagnostic{node.location(), name, node.summary(),
                                       "the parameters must be a mapping of keys, e.g. {samples: 64}"});
  if (node.find("plugin") != nullptr)
    throw ConfigError(ConfigDiagnostic{node.find("plugin")->location(), "plugin", node.find("plugin")->text(),
                                       "name the plugin in the call, not in its parameters"});
  node.set("plugin", ConfigNode::scalar(name, node.location()), node.location());
  DiagnosticList diagnostics;
  const PluginBlock block = ParameterValidator(this).validate_plugin(node, kind, to_string(kind), diagnostics);
  diagnostics.throw_if_any();
  PluginContext filled = context;
  if (filled.registry == nullptr) filled.registry = this;
  if (filled.instance.empty()) filled.instance = to_string(kind);
  return create(block, filled);
}

std::unique_ptr<Stage> PluginRegistry::create(const PluginBlock& block, const PluginContext& context) const {
  const PluginInfo& info = get(block.kind, block.plugin);
  std::unique_ptr<Stage> stage;
  try {
    stage = info.factory(block.parameters, context);
  } catch (const ConfigError&) {
    throw;
  } catch (const PluginError&) {
    throw;
  } catch (const std::exception& e) {
    throw PluginError("plugin " + qualified(block.kind, block.plugin) + " (" + info.library +
                      ") failed to construct for '" + context.instance + "': " + e.what());
  } catch (...) {
    throw PluginError("plugin " + qualified(block.kind, block.plugin) + " (" + info.library +
                      ") failed to construct for '" + context.instance + "': unknown exception");
  }
  if (!stage)
    throw PluginError("plugin " + qualified(block.kind, block.plugin) + " (" + info.library + ") returned no object");
  return stage;
}

std::string PluginRegistry::builtin_plugin_dir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&PluginRegistry::builtin_plugin_dir), &info) == 0 || info.dli_fname == nullptr)
    return "";
  std::error_code ec;
  const fs::path dir = fs::path(info.dli_fname).parent_path() / "saferpath" / "plugins";
  const fs::path canonical = fs::weakly_canonical(dir, ec);
  return (ec ? dir.lexically_normal() : canonical).string();
}

std::vector<std::string> PluginRegistry::search_path(const std::vector<std::string>& config_paths) {
  std::vector<std::string> out;
  if (const char* env = std::getenv("SAFERPATH_PLUGIN_PATH")) {
    std::stringstream parts(env);
    for (std::string p; std::getline(parts, p, ':');)
      if (!p.empty()) out.push_back(p);
  }
  out.insert(out.end(), config_paths.begin(), config_paths.end());
  const std::string builtin = builtin_plugin_dir();
  if (!builtin.empty()) out.push_back(builtin);
  return out;
}

// ---------------------------------------------------------------- PluginContext

std::unique_ptr<Stage> PluginContext::create_stage(const PluginBlock& block, const std::string& child) const {
  if (registry == nullptr) throw PluginError("no plugin registry in the context of '" + instance + "'");
  PluginContext sub;
  sub.robot = robot;
  sub.instance = instance.empty() ? child : instance + "." + child;
  sub.logger = logger.child(child + "/" + block.plugin);
  sub.seed = derive_seed(seed, child);
  sub.registry = registry;
  sub.mission = mission;
  sub.time_limits = time_limits;
  return registry->create(block, sub);
}

void PluginContext::throw_wrong_interface(const PluginBlock& block, InterfaceKind expected) {
  throw PluginError("plugin '" + block.plugin + "' is a " + to_string(block.kind) + " plugin, expected a " +
                    to_string(expected) + " plugin");
}

}  // namespace saferpath
