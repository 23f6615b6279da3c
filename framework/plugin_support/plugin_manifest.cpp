// The manifest of one plugin library. saferpath_add_plugin() compiles this file into every
// plugin library; plugin authors never write it. The library's registration macros fill
// library_entries() during static initialisation (at dlopen).
#include "saferpath/plugin.h"

namespace saferpath::plugin_detail {

std::vector<PluginEntry>& library_entries() {
  static std::vector<PluginEntry> entries;
  return entries;
}

}  // namespace saferpath::plugin_detail

SAFERPATH_PLUGIN_EXPORT const SaferpathPluginManifest* saferpath_plugin_manifest_v1() {
  static const SaferpathPluginManifest manifest{
      static_cast<std::uint32_t>(sizeof(SaferpathPluginManifest)),
      static_cast<std::uint32_t>(alignof(SaferpathPluginManifest)),
      SAFERPATH_ABI_MAJOR,
      SAFERPATH_ABI_MINOR,
      SAFERPATH_VERSION_STRING,
      SAFERPATH_COMPILER_ID,
      SAFERPATH_STDLIB_ID,
      __cplusplus,
      &saferpath::plugin_detail::library_entries()};
  return &manifest;
}
