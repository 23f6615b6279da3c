#pragma once
// Whole-file text reads and atomic writes for results folders (internal to the experiment library).

#include <filesystem>
#include <string>

namespace saferpath::experiment {

// The file's contents ("" when it cannot be read).
std::string read_text_file(const std::filesystem::path& path);

// Writes `text` to `path` through a temporary file renamed into place, so a killed run never
// leaves a half-written file. Throws std::runtime_error naming the file when it cannot write.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace saferpath::experiment
