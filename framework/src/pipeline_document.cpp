#include "saferpath/pipeline_document.h"

#include <filesystem>

#include "saferpath/config_schemas.h"
#include "saferpath/config_validation.h"

namespace saferpath {
namespace fs = std::filesystem;

namespace {

// A plugin_paths entry as an absolute folder: relative to the file it is written in (to the
// working directory for a --set value, which has no line).
std::string absolute_plugin_folder(const ConfigNode& item) {
  fs::path p(item.text());
  if (p.is_relative() && item.location().line > 0) p = fs::path(item.location().file).parent_path() / p;
  return fs::absolute(p).lexically_normal().string();
}

}  // namespace

std::vector<std::string> plugin_paths_of(const ConfigNode& tree) {
  std::vector<std::string> out;
  const ConfigNode* paths = tree.find("plugin_paths");
  if (paths == nullptr || !paths->is_sequence()) return out;
  for (const ConfigNode& item : paths->items())
    if (item.is_scalar() && !item.text().empty()) out.push_back(absolute_plugin_folder(item));
  return out;
}

namespace {

// Rewrites the tree's plugin_paths to absolute folders, so a resolved copy of the document (a
// results folder's config.yaml) loads from anywhere. A folder that does not exist stays an
// optional one (an example's build folder): the registry warns that it is missing.
void resolve_plugin_paths(ConfigNode& tree) {
  ConfigNode* paths = tree.find("plugin_paths");
  if (paths == nullptr || !paths->is_sequence()) return;  // validation reports the wrong type
  for (ConfigNode& item : paths->items())
    if (item.is_scalar() && !item.text().empty()) item = ConfigNode::scalar(absolute_plugin_folder(item), item.location());
}

}  // namespace

ValidatedDocument load_validated_document(const std::string& path, const std::vector<std::string>& overrides,
                                          PluginRegistry& registry, const ParameterSchema& schema,
                                          const std::function<void(ConfigNode&)>& before_validation) {
  ValidatedDocument doc;
  doc.tree = ConfigLoader().load_file(path);
  ConfigLoader::apply_overrides(doc.tree, overrides);
  if (before_validation) before_validation(doc.tree);
  resolve_plugin_paths(doc.tree);
  registry.load_directories(PluginRegistry::search_path(plugin_paths_of(doc.tree)));
  doc.parameters = ParameterValidator(&registry).validate_or_throw(doc.tree, schema);
  return doc;
}

PipelineDocument load_pipeline_document(const std::string& path, const std::vector<std::string>& overrides,
                                        PluginRegistry& registry,
                                        const std::function<void(ConfigNode&)>& before_validation) {
  PipelineDocument doc;
  doc.path = path;
  ValidatedDocument loaded =
      load_validated_document(path, overrides, registry, pipeline_document_schema(), before_validation);
  doc.tree = std::move(loaded.tree);
  doc.parameters = std::move(loaded.parameters);
  doc.robot = RobotDescription::from_parameters(doc.parameters.get_section("robot"));
  doc.seed = static_cast<std::uint64_t>(doc.parameters.get_int("seed"));
  doc.log_level = parse_log_level(doc.parameters.get_enum("log_level"));
  return doc;
}

}  // namespace saferpath
