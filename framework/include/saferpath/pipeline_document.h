#pragma once
// Loading a pipeline file end to end: YAML + extends + --set, plugin discovery, validation.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "saferpath/config_node.h"
#include "saferpath/parameters.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/robot_description.h"

namespace saferpath {

// A validated pipeline file (schema: pipeline_document_schema()).
struct PipelineDocument {
  std::string path;
  ConfigNode tree;        // after extends and overrides, before defaults
  Parameters parameters;  // validated, defaults filled
  RobotDescription robot;
  std::uint64_t seed = 0;
  LogLevel log_level = LogLevel::kWarn;
};

// The `plugin_paths:` of an unvalidated tree, resolved against the file each entry is written
// in. Entries that are not strings are skipped here (validation reports them).
std::vector<std::string> plugin_paths_of(const ConfigNode& tree);

// Any configuration document after the steps every one goes through.
struct ValidatedDocument {
  ConfigNode tree;        // after extends and overrides, before defaults
  Parameters parameters;  // validated against the schema, defaults filled
};

// Loads `path` (YAML + extends), applies `overrides`, loads the plugins of its search path
// (SAFERPATH_PLUGIN_PATH, its plugin_paths:, the built-in folder) into `registry`, and
// validates it strictly against `schema`. `before_validation`, when given, rewrites the tree
// between the overrides and the validation (an experiment's sweep expansion). Throws
// ConfigError listing every problem.
ValidatedDocument load_validated_document(const std::string& path, const std::vector<std::string>& overrides,
                                          PluginRegistry& registry, const ParameterSchema& schema,
                                          const std::function<void(ConfigNode&)>& before_validation = {});

// Loads `path`, applies `overrides` ("a.b=value"), loads the plugins of the search path
// (SAFERPATH_PLUGIN_PATH, the file's plugin_paths:, the built-in folder) into `registry`, and
// validates the whole file. `before_validation`, when given, rewrites the tree after the
// overrides (the ROS node sets its parameters there, each with its own location). Throws
// ConfigError listing every problem.
PipelineDocument load_pipeline_document(const std::string& path, const std::vector<std::string>& overrides,
                                        PluginRegistry& registry,
                                        const std::function<void(ConfigNode&)>& before_validation = {});

}  // namespace saferpath
