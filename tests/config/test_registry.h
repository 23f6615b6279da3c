#pragma once
// An in-process registry with test plugins covering every parameter type.
#include <filesystem>
#include <fstream>
#include <string>

#include "saferpath/plugin_registry.h"

namespace saferpath::test {

// Refiner "probe" (every parameter type, nested depth plugin) and depth "fake_depth".
PluginRegistry make_test_registry();

// A scratch folder under the system temp dir, removed on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  // Writes `text` to path()/name (creating folders) and returns the full path.
  std::string write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

}  // namespace saferpath::test
