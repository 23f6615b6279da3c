#include <dlfcn.h>

#include <filesystem>
#include <string>

#include "saferpath/config_node.h"

namespace saferpath {

std::string shipped_configs_dir() {
  namespace fs = std::filesystem;
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&shipped_configs_dir), &info) != 0 && info.dli_fname != nullptr) {
    std::error_code ec;
    const fs::path installed = fs::path(info.dli_fname).parent_path() / SAFERPATH_LIB_TO_CONFIGS;
    if (fs::is_directory(installed, ec)) return fs::weakly_canonical(installed, ec).string();
  }
  return SAFERPATH_SOURCE_CONFIGS;
}

}  // namespace saferpath
