#pragma once
// Renders parameter schemas as terminal tables and Markdown (the generated config reference).

#include <string>

#include "saferpath/parameters.h"
#include "saferpath/plugin_registry.h"

namespace saferpath::cli {

// A fixed-width table: parameter, type, default, unit, allowed, description. Nested sections
// are flattened to dotted names.
std::string schema_text_table(const ParameterSchema& schema);

// The same as a Markdown table.
std::string schema_markdown_table(const ParameterSchema& schema);

// The whole configuration reference (docs/configuration.md): the pipeline file's own sections,
// then every plugin in `registry` by interface.
std::string configuration_reference(const PluginRegistry& registry);

}  // namespace saferpath::cli
