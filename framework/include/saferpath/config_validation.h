#pragma once
// Strict validation of configuration trees against parameter schemas.

#include <string>

#include "saferpath/config_node.h"
#include "saferpath/parameters.h"

namespace saferpath {

class PluginRegistry;

// Validates configuration against schemas. Every problem of the tree is collected — unknown
// keys (with the nearest valid key), wrong types, out-of-range values, missing required keys,
// unknown plugins (with what exists and the nearest name) — and reported together.
class ParameterValidator {
 public:
  // `registry` resolves kPlugin parameters; may be null when the schema has none.
  explicit ParameterValidator(const PluginRegistry* registry) : registry_(registry) {}

  // Validates `node` (a map, or null meaning "all defaults") as `key_path` against `schema`.
  // Problems are appended to `diagnostics`; the returned value is usable only if none were.
  Parameters validate(const ConfigNode& node, const ParameterSchema& schema,
                      const std::string& key_path, DiagnosticList& diagnostics) const;

  // Validates a whole document; throws ConfigError listing every problem.
  Parameters validate_or_throw(const ConfigNode& root, const ParameterSchema& schema) const;

  // Validates a plugin block `{plugin: NAME, ...}` (or the shorthand `NAME`) of `kind`.
  PluginBlock validate_plugin(const ConfigNode& node, InterfaceKind kind, const std::string& key_path,
                              DiagnosticList& diagnostics) const;

 private:
  // The steps of validate() for one parameter, each true when the value was stored and false
  // after adding a diagnostic (config_validation.cpp).
  bool store_default(const ParameterSpec& spec, const ConfigNode* value, const ConfigNode& block,
                     const std::string& path, DiagnosticList& diagnostics, Parameters::StoredValue& stored) const;
  bool store_given(const ParameterSpec& spec, const ConfigNode& value, const std::string& path,
                   DiagnosticList& diagnostics, Parameters::StoredValue& stored) const;
  static bool store_list(const ParameterSpec& spec, const ConfigNode& value, const std::string& path,
                         DiagnosticList& diagnostics, Parameters::StoredValue& stored);
  const PluginRegistry* registry_;
};

// The resolved configuration with every default filled in, as a tree that to_yaml() prints
// (what `saferpath config dump` writes and every result folder keeps).
ConfigNode to_config_node(const Parameters& parameters);

// The closest of `candidates` to `word` by edit distance, or "" when none is close enough
// to be a plausible typo.
std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace saferpath
