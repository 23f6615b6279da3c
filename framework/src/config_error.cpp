#include "saferpath/config_error.h"

namespace saferpath {
namespace {

std::string join_lines(const std::vector<ConfigDiagnostic>& diagnostics) {
  std::string out;
  for (const ConfigDiagnostic& d : diagnostics) {
    if (!out.empty()) out += '\n';
    out += d.to_string();
  }
  return out;
}

}  // namespace

std::string SourceLocation::to_string() const {
  if (line <= 0) return file.empty() ? "<unknown>" : file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string ConfigDiagnostic::to_string() const {
  std::string out = location.to_string() + ": error: " + (key_path.empty() ? "<document>" : key_path);
  if (!value.empty()) out += " = '" + value + "'";
  return out + ": " + rule;
}

ConfigError::ConfigError(std::vector<ConfigDiagnostic> diagnostics)
    : std::runtime_error(join_lines(diagnostics)), diagnostics_(std::move(diagnostics)) {}

ConfigError::ConfigError(ConfigDiagnostic diagnostic)
    : ConfigError(std::vector<ConfigDiagnostic>{std::move(diagnostic)}) {}

void DiagnosticList::throw_if_any() const {
  if (!items_.empty()) throw ConfigError(items_);
}

}  // namespace saferpath
