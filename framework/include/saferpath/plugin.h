#pragma once
// Writing a plugin: one registration macro per class, nothing else.
//
//   class MyRefiner : public saferpath::Refiner {
//    public:
//     static saferpath::ParameterSchema schema();   // what it accepts
//     MyRefiner(const saferpath::Parameters&, const saferpath::PluginContext&);
//     saferpath::Refinement refine(const saferpath::RefinementRequest&) override;
//   };
//   SAFERPATH_REGISTER_PLUGIN(MyRefiner, "my_refiner", "One line saying what it does")
//
// and in CMake: saferpath_add_plugin(my_plugins SOURCES my_refiner.cpp). The CMake helper
// compiles the library's manifest (the one exported C symbol below) into it.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "saferpath/interface_kind.h"
#include "saferpath/parameters.h"
#include "saferpath/plugin_context.h"
#include "saferpath/version.h"

#if defined(__clang__)
#define SAFERPATH_COMPILER_ID "clang " __clang_version__
#elif defined(__GNUC__)
#define SAFERPATH_COMPILER_ID "GCC " __VERSION__
#else
#define SAFERPATH_COMPILER_ID "unknown"
#endif

#if defined(_LIBCPP_VERSION)
#define SAFERPATH_STDLIB_ID "libc++"
#elif defined(__GLIBCXX__)
#if _GLIBCXX_USE_CXX11_ABI
#define SAFERPATH_STDLIB_ID "libstdc++ cxx11-abi"
#else
#define SAFERPATH_STDLIB_ID "libstdc++ old-abi"
#endif
#else
#define SAFERPATH_STDLIB_ID "unknown"
#endif

#define SAFERPATH_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))
#define SAFERPATH_MANIFEST_SYMBOL "saferpath_plugin_manifest_v1"

extern "C" {
// The C-level hand-shake a host reads before touching any C++ in the library. Only plain
// C fields; `entries` is interpreted only after every check has passed.
struct SaferpathPluginManifest {
  std::uint32_t struct_size;     // sizeof(SaferpathPluginManifest) in the plugin
  std::uint32_t struct_align;    // alignof(SaferpathPluginManifest) in the plugin
  std::uint32_t abi_major;       // SAFERPATH_ABI_MAJOR the plugin was built with
  std::uint32_t abi_minor;       // SAFERPATH_ABI_MINOR the plugin was built with
  const char* framework_version; // SAFERPATH_VERSION_STRING of the SDK it was built with
  const char* compiler;          // SAFERPATH_COMPILER_ID
  const char* standard_library;  // SAFERPATH_STDLIB_ID
  long cplusplus;                // __cplusplus
  const void* entries;           // const std::vector<saferpath::PluginEntry>*
};
typedef const SaferpathPluginManifest* (*SaferpathManifestFunction)();
}

namespace saferpath {

using PluginFactory =
    std::function<std::unique_ptr<Stage>(const Parameters& parameters, const PluginContext& context)>;

// One plugin class of a library.
struct PluginEntry {
  InterfaceKind kind;
  std::string name;
  std::string description;
  ParameterSchema (*schema)();
  PluginFactory factory;
};

namespace plugin_detail {

// The entries of the library being built (defined by the manifest source that
// saferpath_add_plugin() adds; hidden, so every plugin library has its own list).
__attribute__((visibility("hidden"))) std::vector<PluginEntry>& library_entries();

template <class T>
struct Registrar {
  Registrar(const char* name, const char* description) {
    static_assert(std::is_base_of_v<Stage, T>, "a plugin class must implement a stage interface");
    static_assert(std::is_constructible_v<T, const Parameters&, const PluginContext&>,
                  "a plugin class needs a constructor (const Parameters&, const PluginContext&)");
    library_entries().push_back(PluginEntry{
        T::kKind, name, description, &T::schema,
        [](const Parameters& parameters, const PluginContext& context) -> std::unique_ptr<Stage> {
          return std::make_unique<T>(parameters, context);
        }});
  }
};

}  // namespace plugin_detail
}  // namespace saferpath

#define SAFERPATH_DETAIL_CONCAT2(a, b) a##b
#define SAFERPATH_DETAIL_CONCAT(a, b) SAFERPATH_DETAIL_CONCAT2(a, b)

// Registers `Class` (implementing one stage interface) under `name` in this library's manifest.
#define SAFERPATH_REGISTER_PLUGIN(Class, name, description)                        \
  namespace {                                                                      \
  const ::saferpath::plugin_detail::Registrar<Class> SAFERPATH_DETAIL_CONCAT(      \
      saferpath_registrar_, __LINE__){name, description};                          \
  }
