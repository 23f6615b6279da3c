#pragma once
// Errors in configuration, each tied to the place in a file where it was written.

#include <stdexcept>
#include <string>
#include <vector>

namespace saferpath {

// Where a configuration value came from. `file` is the path as opened (or "--set" for a
// command-line override, with `line` = 0); line and column are 1-based, 0 = unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  // "file:line:column", or "file" when the line is unknown.
  std::string to_string() const;
};

// One configuration problem: where, which key, which value, and the rule it breaks.
struct ConfigDiagnostic {
  SourceLocation location;
  std::string key_path;  // dotted path from the document root, e.g. "pipeline.refiner.iterations"
  std::string value;     // the offending value as written ("" when the key is missing)
  std::string rule;      // what is wrong / what is required

  // "file:line:col: error: key_path = 'value': rule"
  std::string to_string() const;
};

// Thrown when configuration is invalid. Carries every problem found, not just the first.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<ConfigDiagnostic> diagnostics);
  explicit ConfigError(ConfigDiagnostic diagnostic);

  const std::vector<ConfigDiagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<ConfigDiagnostic> diagnostics_;
};

// Collects diagnostics during validation.
class DiagnosticList {
 public:
  void add(ConfigDiagnostic diagnostic) { items_.push_back(std::move(diagnostic)); }
  void add(const SourceLocation& where, std::string key_path, std::string value,
           std::string rule) {
    items_.push_back({where, std::move(key_path), std::move(value), std::move(rule)});
  }
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<ConfigDiagnostic>& items() const { return items_; }
  // Throws ConfigError with everything collected, if anything was.
  void throw_if_any() const;

 private:
  std::vector<ConfigDiagnostic> items_;
};

}  // namespace saferpath
