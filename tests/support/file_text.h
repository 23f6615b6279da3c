#pragma once
// A whole file as text (bytes as they are), for tests that compare results files.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace saferpath::test {

// The contents of `path`; "" when it cannot be read (the comparison then fails visibly).
inline std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace saferpath::test
