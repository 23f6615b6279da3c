#pragma once
// Finding, loading and instantiating plugins.

#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "saferpath/interface_kind.h"
#include "saferpath/logger.h"
#include "saferpath/parameters.h"
#include "saferpath/plugin.h"
#include "saferpath/plugin_context.h"

namespace saferpath {

// A library could not be loaded. Each reason has its own message naming the library.
class PluginLoadError : public std::runtime_error {
 public:
  enum class Reason {
    kBroken,       // not a loadable ELF shared library for this process, or truncated (checked before dlopen)
    kOpenFailed,   // dlopen failed (message quotes dlerror(): missing file, unresolved symbol)
    kNotAPlugin,   // no SAFERPATH_MANIFEST_SYMBOL in the library
    kAbiMismatch,  // built for another ABI, manifest layout or standard library
    kBadManifest,  // manifest present but unusable (null entries, empty names)
    kDuplicate,    // a (interface, name) already provided by another library
  };
  PluginLoadError(Reason reason, std::string library, const std::string& message)
      : std::runtime_error(message), reason_(reason), library_(std::move(library)) {}
  Reason reason() const { return reason_; }
  const std::string& library() const { return library_; }

 private:
  Reason reason_;
  std::string library_;
};

// A plugin could not be found or constructed.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A registered plugin.
struct PluginInfo {
  InterfaceKind kind;
  std::string name;
  std::string description;
  std::string library;  // path of the shared library, or "<built-in>"
  ParameterSchema schema;
  PluginFactory factory;
};

// A loaded plugin library and what its manifest said.
struct LibraryInfo {
  std::string path;
  std::string framework_version;
  std::string compiler;
  std::uint32_t abi_major = 0, abi_minor = 0;
  std::vector<std::string> plugins;  // "interface/name"
};

// Loads plugin libraries and creates plugin instances.
//
// Libraries are opened with dlopen(RTLD_NOW | RTLD_LOCAL) and never closed while the process
// runs (objects and schemas they created stay valid). Before dlopen the file's ELF headers are
// checked against its size (a truncated library would fault inside the loader); after it the
// manifest is checked — layout size and alignment, ABI major/minor, standard library — before
// any plugin code runs.
//
// Thread-safety: loading and add() are not thread-safe; once loading is done, all const
// methods (look-ups, create) may be called from several threads.
class PluginRegistry {
 public:
  explicit PluginRegistry(Logger logger = Logger());

  // Loads one library. Throws PluginLoadError. A library already loaded (same real path) is
  // skipped. Duplicate names are refused entry by entry; the library's other entries load.
  void load_library(const std::string& path);

  // Loads every "*.so" file directly inside each directory (sorted by name). Missing
  // directories are skipped with a warning (the installed folder silently). Failures do not stop
  // the scan: they are logged and kept in failures().
  void load_directories(const std::vector<std::string>& directories);

  // Every folder load_directories() was given, in order, and those of them that did not exist.
  const std::vector<std::string>& searched_folders() const { return searched_; }
  const std::vector<std::string>& missing_folders() const { return missing_; }

  // Load problems collected by load_directories().
  const std::vector<PluginLoadError>& failures() const { return failures_; }

  // Registers an in-process plugin (embedding, tests). Throws PluginLoadError(kDuplicate).
  void add(PluginInfo info);

  // The plugin, or nullptr.
  const PluginInfo* find(InterfaceKind kind, const std::string& name) const;

  // The plugin, or throws PluginError: "no refiner plugin named 'x'; available refiner
  // plugins: a, b; did you mean 'y'?; 'x' is a tracker plugin; searched: FOLDERS (missing: ...)"
  // — or, for a name two libraries provide, an error naming both.
  const PluginInfo& get(InterfaceKind kind, const std::string& name) const;

  // Registered plugins of one interface (or all), sorted by interface then name.
  std::vector<const PluginInfo*> list(std::optional<InterfaceKind> kind = std::nullopt) const;

  // Names of one interface's plugins, sorted.
  std::vector<std::string> names(InterfaceKind kind) const;

  const std::vector<LibraryInfo>& libraries() const { return libraries_; }

  // Creates the plugin selected by `block`. Throws PluginError naming the plugin and the
  // message when its factory throws (ConfigError from Parameters::fail passes through as is).
  std::unique_ptr<Stage> create(const PluginBlock& block, const PluginContext& context) const;

  // One call from a plugin's name and parameters to a typed object, for programs that drive
  // plugins themselves (docs/embedding.md): T is the interface (Refiner, TraversabilityMapper,
  // Tracker, ...); `parameters_yaml` is the block's keys as YAML ("{samples: 64, iterations: 20}";
  // "" = every default), validated against the plugin's schema and its checks exactly as in a
  // config file (ConfigError naming `source`, the line, key and rule); then the plugin is
  // constructed with `context` (robot required; registry and instance filled in when unset).
  // Throws PluginError for an unknown name (listing what exists) or a failed construction.
  template <class T>
  std::unique_ptr<T> create(const std::string& name, const std::string& parameters_yaml, const PluginContext& context,
                            const std::string& source = "<parameters>") const {
    std::unique_ptr<Stage> stage = create_named(T::kKind, name, parameters_yaml, context, source);
    T* typed = dynamic_cast<T*>(stage.get());
    if (typed == nullptr) throw PluginError("plugin '" + name + "' did not create a " + to_string(T::kKind));
    stage.release();
    return std::unique_ptr<T>(typed);
  }

  // create<T>() without the type: the Stage of interface `kind`.
  std::unique_ptr<Stage> create_named(InterfaceKind kind, const std::string& name, const std::string& parameters_yaml,
                                      const PluginContext& context, const std::string& source = "<parameters>") const;

  // The plugin search path, in order: the entries of $SAFERPATH_PLUGIN_PATH (':'-separated),
  // `config_paths` (the config's plugin_paths:), then the folder installed beside the core
  // library (build tree: build/lib/saferpath/plugins; install: <prefix>/lib/saferpath/plugins).
  static std::vector<std::string> search_path(const std::vector<std::string>& config_paths = {});

  // The folder of the plugins shipped with this core library.
  static std::string builtin_plugin_dir();

 private:
  void register_entry(PluginInfo info);
  Logger logger_;
  std::map<std::pair<InterfaceKind, std::string>, PluginInfo> plugins_;
  std::map<std::pair<InterfaceKind, std::string>, std::vector<std::string>> duplicates_;
  std::vector<LibraryInfo> libraries_;
  std::vector<std::string> loaded_real_paths_;
  std::vector<PluginLoadError> failures_;
  std::vector<std::string> searched_, missing_;
};

}  // namespace saferpath
